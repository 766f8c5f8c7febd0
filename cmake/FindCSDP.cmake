# CSDP (Debian libsdp-dev) ships a C library and headers under csdp/, no CMake or pkg-config file:
# CSDP::CSDP from the library (its shared object links LAPACK, BLAS itself).
find_path(CSDP_INCLUDE_DIR NAMES csdp/declarations.h)
find_library(CSDP_LIBRARY NAMES sdp)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(CSDP REQUIRED_VARS CSDP_LIBRARY CSDP_INCLUDE_DIR)
if(CSDP_FOUND AND NOT TARGET CSDP::CSDP)
  add_library(CSDP::CSDP UNKNOWN IMPORTED)
  set_target_properties(CSDP::CSDP PROPERTIES IMPORTED_LOCATION "${CSDP_LIBRARY}"
                        INTERFACE_INCLUDE_DIRECTORIES "${CSDP_INCLUDE_DIR}")
endif()
