# Every dependency is a Debian package, found the CMake way. scripts/bootstrap installs them.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode>=0.16)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

# pdw needs ODE's double-precision build: single precision cannot hold a walker's energy
# to the accuracy the tests demand. Ask the library itself, not its headers.
if(NOT DEFINED PDW_ODE_IS_DOUBLE)
  set(_probe ${CMAKE_BINARY_DIR}/ode_precision_probe.cpp)
  file(WRITE ${_probe} [=[
#include <ode/ode.h>
int main() {
  dInitODE2(0);
  const int ok = dCheckConfiguration("ODE_double_precision") && sizeof(dReal) == sizeof(double);
  dCloseODE();
  return ok ? 0 : 1;
}
]=])
  try_run(_run_result _compile_result ${CMAKE_BINARY_DIR}/ode_precision_probe SOURCES ${_probe}
          LINK_LIBRARIES PkgConfig::ODE COMPILE_OUTPUT_VARIABLE _probe_log)
  if(NOT _compile_result)
    message(FATAL_ERROR "Could not compile a program against ODE:\n${_probe_log}")
  endif()
  if(NOT _run_result EQUAL 0)
    message(FATAL_ERROR "The ODE found is not the double-precision build; install Debian's libode-dev (dDOUBLE).")
  endif()
  set(PDW_ODE_IS_DOUBLE TRUE CACHE INTERNAL "ODE is the double-precision build")
  message(STATUS "ODE ${ODE_VERSION}: double precision")
endif()
