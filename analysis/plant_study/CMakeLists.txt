# plant_study: the study of a user's plant (plants/input_affine_plant.hpp). A user's executable links
# it with smcv::cli. Interval enclosures are instantiated in the user's translation units (the plant's
# dynamics are templates), so its users compile as the calculators do: no contraction into FMA, no
# assumption of round-to-nearest (numerics/interval.hpp).
smcv_library(plant_study SOURCES plant_model.cpp plant_bounds.cpp plant_scenario.cpp plant_simulation.cpp plant_campaign.cpp plant_design.cpp plant_relay.cpp plant_report.cpp plant_study.cpp
  DEPS smcv::study_siso_csmc smcv::proofs_check_plant smcv::controllers_relay_smc smcv::report_parts PRIVATE_DEPS PkgConfig::NLOPT smcv::step_timing)
target_compile_options(smcv_plant_study PUBLIC -ffp-contract=off -frounding-math)
