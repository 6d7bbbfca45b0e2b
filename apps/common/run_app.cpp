// run_app (run_app.hpp).
#include "run_app.hpp"

#include <exception>
#include <iostream>

#include "omp_wait_policy.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/stages/output_folder.hpp"

namespace sedrock::app {

int run_app(const char* name, int argc, char** argv, int (*body)(int, char**)) {
  apply_omp_wait_policy(argv);  // may execute the app again, before it has done anything
  set_output_app_name(name);
  try {
    return body(argc, argv);
  } catch (const dem::InputError& e) {
    std::cerr << name << ": error: " << e.what() << std::endl;
    return 2;
  } catch (const dem::SimulationError& e) {
    std::cerr << name << ": error: " << e.what() << std::endl;
    return 3;
  } catch (const std::exception& e) {
    std::cerr << name << ": error: " << e.what() << std::endl;
    return 2;
  }
}

}  // namespace sedrock::app
