# Section 5.1 (Algorithms 2, 3, the robot's constraint bound and computed torque) and Section 5.2
# (contour graph, safety geometry, Algorithm 4, header-only).
smcv_library(controllers_constrained_smc SOURCES constrained_smc/csmc.cpp constrained_smc/constraint_bounds.cpp constrained_smc/incremona.cpp
  DEPS smcv::core smcv::plants fmt::fmt)
smcv_library(controllers_safety DEPS smcv::controllers_constrained_smc)
# Section 4.1.2: model-free control on the identified local model: min-norm least squares and the
# predictive controller (ALGLIB minqp, private to predictive.cpp, or numerics/box_qp).
smcv_library(controllers_model_free SOURCES model_free/min_ls.cpp model_free/predictive.cpp
  DEPS smcv::plants smcv::numerics fmt::fmt PRIVATE_DEPS ALGLIB::ALGLIB)
# Section 4.2: the chattering-mitigated SMC (Algorithm 1) and the adaptive SMC baselines of Table 4.3;
# Section 2.1.7: Edwards-Shtessel.
smcv_library(controllers_adaptive_smc
  SOURCES adaptive_smc/cm_smc.cpp adaptive_smc/plestan_asmc.cpp adaptive_smc/huang_asmc.cpp adaptive_smc/edwards_shtessel.cpp
  DEPS smcv::core Eigen3::Eigen fmt::fmt)
# Section 2.1.1: linear SMC, regular form, sliding surface by poles or LQR, unit-vector control, output feedback
# (the reduced static output feedback problem by ALGLIB minns, private to output_feedback.cpp).
smcv_library(controllers_linear_smc SOURCES linear_smc/linear_smc.cpp linear_smc/integral_tracking.cpp linear_smc/unmatched.cpp
  linear_smc/output_feedback.cpp DEPS smcv::numerics_slicot PRIVATE_DEPS ALGLIB::ALGLIB)
# Section 2.1.6: the fast terminal sliding manifold, the terminal chain for r = 2 ... 6, their convergence times.
smcv_library(controllers_terminal_smc SOURCES terminal_smc/fast_terminal.cpp terminal_smc/terminal_chain.cpp DEPS smcv::core fmt::fmt)
# Section 2.1.2: the nonlinear MIMO relay controller with gains from (I - D) k = z.
smcv_library(controllers_relay_smc SOURCES relay_smc/mimo_relay.cpp DEPS smcv::core Eigen3::Eigen fmt::fmt)
# Section 2.1.5: the super-twisting controller, its Lyapunov gain condition and convergence time.
smcv_library(controllers_higher_order_smc SOURCES higher_order_smc/super_twisting.cpp higher_order_smc/arbitrary_order.cpp DEPS smcv::numerics_slicot)
