# dem tests
