# Numerical building blocks below controllers/, estimators/ and proofs_check/. The interval type and
# the Ipopt NLP wrapper (Ipopt private to its source); SLICOT and CSDP each behind their own wrapper.
smcv_library(numerics SOURCES ipopt_problem.cpp box_qp.cpp soft_row_qp.cpp DEPS smcv::core Boost::boost Eigen3::Eigen fmt::fmt PRIVATE_DEPS PkgConfig::IPOPT)
# -frounding-math: see proofs_check/CMakeLists.txt.
target_compile_options(smcv_numerics PRIVATE -frounding-math)
smcv_library(numerics_slicot SOURCES slicot.cpp DEPS smcv::core Eigen3::Eigen fmt::fmt PRIVATE_DEPS SLICOT::SLICOT)
smcv_library(numerics_sdp SOURCES sdp.cpp DEPS smcv::core Eigen3::Eigen fmt::fmt PRIVATE_DEPS CSDP::CSDP)
