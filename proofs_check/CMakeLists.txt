smcv_library(proofs_check
  SOURCES ipopt_problem.cpp terminal_root.cpp csmc_bounds.cpp psi_bound.cpp
  DEPS smcv::controllers smcv::plants Boost::boost PkgConfig::IPOPT fmt::fmt)
