// Every app's entry and exit: the OpenMP wait setting, the folder manifest's writer name, and the
// error boundary that turns exceptions into exit codes.
#pragma once

namespace sedrock::app {

/// @brief Run an app's body: dem::InputError and other errors become "NAME: error: ..." on stderr
/// and exit code 2, dem::SimulationError exit code 3.
int run_app(const char* name, int argc, char** argv, int (*body)(int, char**));

}  // namespace sedrock::app
