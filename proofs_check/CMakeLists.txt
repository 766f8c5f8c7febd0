smcv_library(proofs_check
  SOURCES ipopt_problem.cpp terminal_root.cpp csmc_bounds.cpp psi_bound.cpp safety_bounds.cpp stop_zone_exact.cpp
  DEPS smcv::controllers smcv::plants Boost::boost PkgConfig::IPOPT fmt::fmt)
# CGAL (header-only, heavy) is private: only stop_zone_exact.cpp includes it.
target_link_libraries(smcv_proofs_check PRIVATE CGAL::CGAL)
