# Chapter 3: the filter model and covariance helpers shared by the filters, then one target per filter.
smcv_library(estimators_common SOURCES common/covariance.cpp DEPS smcv::core smcv::plants fmt::fmt)
smcv_library(estimators_svsf SOURCES svsf/svsf.cpp DEPS smcv::estimators_common)
smcv_library(estimators_kalman SOURCES kalman/ekf.cpp DEPS smcv::estimators_common)
smcv_library(estimators_combined SOURCES combined/combined_filter.cpp DEPS smcv::estimators_common)
# Chapter 4: the local linear (NARX) model, its state-space form and its Kalman-filter identification.
smcv_library(estimators_narx SOURCES narx/narx_identifier.cpp DEPS smcv::estimators_common smcv::plants)
# Chapter 2, Section 2.2: the sliding-mode observers (Utkin, Walcott-Zak with CSDP, Edwards-Spurgeon
# with SLICOT), Levant's differentiator (also as the observer of an input-affine plant, in Phi's coordinates)
# and Barbot's triangular observer.
smcv_library(estimators_sliding_observers
  SOURCES sliding_observers/output_coordinates.cpp sliding_observers/utkin_observer.cpp sliding_observers/walcott_zak.cpp
          sliding_observers/edwards_spurgeon.cpp sliding_observers/levant_differentiator.cpp sliding_observers/barbot_observer.cpp
  DEPS smcv::numerics_slicot smcv::numerics_sdp smcv::plants)
