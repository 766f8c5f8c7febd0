# SLICOT (Debian libslicot-dev) ships a Fortran library only, no header, CMake or pkg-config file:
# SLICOT::SLICOT from the library (its shared object links LAPACK, BLAS and libgfortran itself).
find_library(SLICOT_LIBRARY NAMES slicot)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SLICOT REQUIRED_VARS SLICOT_LIBRARY)
if(SLICOT_FOUND AND NOT TARGET SLICOT::SLICOT)
  add_library(SLICOT::SLICOT UNKNOWN IMPORTED)
  set_target_properties(SLICOT::SLICOT PROPERTIES IMPORTED_LOCATION "${SLICOT_LIBRARY}")
endif()
