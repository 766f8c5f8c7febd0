#!/usr/bin/env python3
"""Mutation harness: does the test suite notice a small wrong change?

No packaged C++ mutation tool is in Debian 12 (mull, dextool and universalmutator are not packaged),
so this script applies a fixed list of single-token mutations, one at a time, to the library code
(controllers, estimators, plants, proofs_check), rebuilds the Release tree incrementally, runs the
non-slow tests (stopping at the first failure) and restores the file. A mutation is "killed" when a
test fails, "survived" when all pass, "stillborn" when it does not compile.

  python3 scripts/mutate.py [--build build/release] [--only N,...] [--json out/mutation/result.json]

The source tree is restored after every mutation, also on Ctrl-C.
"""
import argparse
import json
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# (file, original, mutated, what it breaks)
MUTATIONS = [
    ("controllers/constrained_smc/constraint_bounds.hpp", "T(-2.0 * a_c) * e * qdot", "T(-1.0 * a_c) * e * qdot",
     "(5.166) rate of the bound halved"),
    ("controllers/constrained_smc/csmc_laws.hpp", "return ydot - alpha * er - beta * core::signed_pow(er, gamma);",
     "return ydot - alpha * er + beta * core::signed_pow(er, gamma);", "(5.39) sign of the terminal term"),
    ("controllers/constrained_smc/csmc_laws.hpp", "T(p.beta * p.gamma) * pw.gain_pow", "T(p.beta) * pw.gain_pow",
     "(5.46) terminal gain without gamma"),
    ("controllers/constrained_smc/csmc_laws.hpp", "(mu + p.Psi_M * std::numbers::sqrt2)", "(mu + p.Psi_M)",
     "reaching constant without sqrt2"),
    ("controllers/constrained_smc/csmc_laws.hpp", "-s * (k - gain / T(p.Gamma_M) * speed)",
     "-s * (k + gain / T(p.Gamma_M) * speed)", "(5.46) second branch sign"),
    ("controllers/constrained_smc/csmc_laws.hpp", "const auto active = out.sigma_c[i] > T(0.0);",
     "const auto active = out.sigma_c[i] > T(0.1);", "Algorithm 3 branch threshold"),
    ("controllers/constrained_smc/csmc_laws.hpp", "core::sat(out.sigma_r / T(p.eps_r))", "core::sat(out.sigma_r / T(2 * p.eps_r))",
     "(5.56) boundary layer doubled"),
    ("controllers/constrained_smc/csmc_laws.hpp", "const T s = T(s_ci) * core::sat(core::where_positive(sigma_ci) / T(p.eps_c[i]));",
     "const T s = T(s_ci) * core::sgn(sigma_ci);", "(5.57) smoothing dropped"),
    ("controllers/safety/contour_graph.hpp", "T(m) * (x * vx + y * vy) / r, T(0.0)",
     "T(0.5 * m) * (x * vx + y * vy) / r, T(0.0)", "(5.217) rate halved"),
    ("controllers/safety/safety_geometry.hpp", "return std::max(std::abs(qd(0)), std::abs(qd(1))) * (d1 + 2.0 * d2);",
     "return std::max(std::abs(qd(0)), std::abs(qd(1))) * (d1 + d2);", "(5.264) speed bound factor"),
    ("plants/two_link_robot.hpp", "return {h * qd[1], h * (qd[0] + qd[1]), -h * qd[0], T(0.0)};",
     "return {h * qd[1], h * qd[1], -h * qd[0], T(0.0)};", "C(q, q') (1,2) entry"),
    ("plants/two_link_robot.hpp", "return {T(p.g1) * t.c1 + T(p.g2) * t.c12, T(p.g2) * t.c12};",
     "return {T(p.g1) * t.c1 + T(p.g2) * t.c12, T(p.g1) * t.c12};", "g(q) second entry"),
    ("plants/two_link_robot.hpp", "force_y * (T(p.d1) * t.c1 + T(p.d2) * t.c12), force_y * (T(p.d2) * t.c12)",
     "force_y * (T(p.d1) * t.c1 + T(p.d2) * t.c12), force_y * (T(p.d1) * t.c12)", "xi(q, Fy) payload torque"),
    ("plants/cstr.cpp", "const double dk_dT = k * p.E_R / (x(1) * x(1));", "const double dk_dT = k * p.E_R / x(1);",
     "Jacobian dk/dT"),
    ("plants/cstr.cpp", "p.q / p.V * (p.CAf - x(0)) - k * x(0)", "p.q / p.V * (p.CAf - x(0)) - k",
     "(3.101) reaction term"),
    ("estimators/svsf/svsf.cpp", "phi.cwiseProduct(e_post_.cwiseAbs())", "phi.cwiseProduct(e_prior.cwiseAbs())",
     "(3.15) previous vs current error"),
    ("estimators/kalman/ekf.cpp", "const core::Mat2 prior = F * P_ * F.transpose() + Q_;",
     "const core::Mat2 prior = F * P_ * F.transpose() + 0.5 * Q_;", "EKF prediction with 0.5 Q"),
    ("estimators/kalman/ekf.cpp", "(core::Mat2::Identity() - K) * pred_.P_prior()",
     "(core::Mat2::Identity() - 0.5 * K) * pred_.P_prior()", "EKF covariance update"),
    ("estimators/kalman/ekf.cpp", "pred_.R() - K_ * pred_.R());", "pred_.R() - 0.5 * K_ * pred_.R());",
     "(3.45) optimal-gain covariance"),
    ("estimators/combined/combined_filter.cpp", "(1 - p_.alpha_bar - p_.beta_bar) * P_dagger_;",
     "(1 - p_.alpha_bar) * P_dagger_;", "(3.85) weight of the previous covariance"),
    ("estimators/combined/combined_filter.cpp", "Xi_.diagonal() += (1 - p_.iota_bar) * svsf_gain;",
     "Xi_.diagonal() += svsf_gain;", "(3.74) combined gain"),
    ("estimators/combined/combined_filter.cpp", "(std::abs(e(0)) <= p_.psi[0]) ? 1.0 : 0.0",
     "(std::abs(e(0)) <= 0.5 * p_.psi[0]) ? 1.0 : 0.0", "(3.77) switching Theta"),
    ("estimators/common/covariance.cpp", "const double d1 = l1 > 0 ? l1 : eta * r_t(0, 0);",
     "const double d1 = l1 > 0 ? l1 : r_t(0, 0);", "(3.66) PSD repair without eta"),
    ("proofs_check/constrained_smc/csmc_bounds.cpp",
     "r.tau2 = certified((r.er_M_star.value - r.er_M.value) * std::numbers::sqrt2 / pr.mu_e, tau2);",
     "r.tau2 = certified((r.er_M_star.value - r.er_M.value) / pr.mu_e, tau2);", "(5.123) tau2 without sqrt2"),
    ("proofs_check/constrained_smc/csmc_bounds.cpp",
     "r.rho = certified(std::min(p.mu_r / std::numbers::sqrt2, p.mu_alpha * p.eta_m), rho_enc);",
     "r.rho = certified(std::min(p.mu_r / 2, p.mu_alpha * p.eta_m), rho_enc);", "(5.97) rho"),
    ("proofs_check/safety/safety_bounds.cpp",
     "const Interval alpha = Interval(p.eta_dot_M) / Interval(p.eta_m) + Interval(p.mu_alpha);",
     "const Interval alpha = Interval(p.eta_dot_M) / Interval(p.eta_m);", "(5.41) alpha without mu_alpha"),
    ("numerics/interval.hpp", "return error_sign < 0 ? pred(r) : r;", "return r;",
     "outward rounding of lower ends"),
    ("proofs_check/common/terminal_root.cpp", "nlp.x_upper = {rhs / alpha};", "nlp.x_upper = {0.5 * rhs / alpha};",
     "root search interval"),
    # Chapter 4 and the a priori tolerances (added with them).
    ("plants/three_tank.cpp", "const double Q10 = flow(p.gamma2, p.Sn, h1);", "const double Q10 = flow(p.gamma1, p.Sn, h1);",
     "(4.49) outflow of tank 1 on gamma1"),
    ("plants/narx_model.cpp", "if (nb > 0) out.B.block(ny, 0, m, m).setIdentity();", "",
     "(4.20) u_k not entering the input delays"),
    ("estimators/narx/narx_identifier.cpp", "P_.noalias() += params_.beta * (Kt_.transpose() * Kt_);", "",
     "(4.14) Joseph form without K R K^T"),
    ("controllers/model_free/min_ls.cpp", "w_.head(rank_).array() /= s.head(rank_).array();",
     "w_.head(rank_).array() *= s.head(rank_).array();", "(4.28) Sigma instead of Sigma^-1"),
    ("controllers/model_free/predictive.cpp", "const int c = std::min(j, nc - 1);", "const int c = std::min(j + 1, nc - 1);",
     "(4.42) move blocking shifted by one"),
    ("proofs_check/constrained_smc/sampling_tolerance.cpp", "U_r + K_c * K_c / (4 * U_r)", "U_r + K_c * K_c / (8 * U_r)",
     "bound of (5.57)'s output halved in its quadratic term"),
    ("controllers/model_free/predictive.cpp", "        s.c[i][j] = TMf_(i, j);", "        s.c[i][j] = 0.0;",
     "(B.6) soft constraint rows without the input's effect"),
    ("controllers/adaptive_smc/cm_smc.cpp", "if (outside_) k_ += dt * p_.kappa * std::abs(sigma);", "",
     "Algorithm 1 without the gain law (4.66)"),
    ("controllers/adaptive_smc/cm_smc.cpp", "k_ = cm_smc_mu(p_, p_.psi);   // reset", "",
     "Algorithm 1 without the reset"),
    ("controllers/adaptive_smc/plestan_asmc.cpp", "if (!inside_) k2bar_ = k_;", "",
     "Algorithm 5: k2bar not taken at the layer entry"),
    ("proofs_check/model_free/cm_smc_bounds.cpp", "const double T = root <= tau_sat ? root : tau_sat + (S1(tau_sat) - layer) / gamma;",
     "const double T = root;", "return time without the input limit's phase"),
    ("proofs_check/model_free/cstr_sliding_dynamics.hpp", "return {-lf2 / c2 - lambda * f1 / c,", "return {-lf2 / c2 + lambda * f1 / c,",
     "(4.85) sign of the lambda term"),
    ("controllers/linear_smc/linear_smc.cpp", "ks_ = SB.norm() * p.xi_M + p.gamma;", "ks_ = p.gamma;",
     "(2.25) gain without the uncertainty term"),
    ("controllers/linear_smc/linear_smc.cpp", "S_bar << -placed.F, Eigen::MatrixXd::Identity(m, m);",
     "S_bar << placed.F, Eigen::MatrixXd::Identity(m, m);", "(2.9) sign of M from the placed gain"),
    ("controllers/linear_smc/linear_smc.cpp", "u_ -= (ks_ / std::max(norm, p_.delta)) * unit_;", "u_ -= (ks_ / norm) * unit_;",
     "(2.119) boundary layer dropped"),
    ("controllers/relay_smc/mimo_relay.cpp", "z_.noalias() = p_.D * v_.cwiseAbs();", "z_.setZero();",
     "(2.97) the coupling term of z dropped"),
    ("controllers/terminal_smc/fast_terminal.cpp", "/ (p.alpha * (1 - p.gamma));   // (2.142)", "/ (p.alpha * (1 + p.gamma));   // (2.142)",
     "(2.142) 1 - gamma written 1 + gamma"),
    ("numerics/slicot.cpp", 'sb03md_("C", "B", "N", "T",', 'sb03md_("C", "B", "N", "N",',
     "SB03MD with op(A) = A instead of A^T"),
    ("controllers/higher_order_smc/super_twisting.cpp", "M(0, 0) += tau * b.psi_dot_M * b.psi_dot_M;",
     "M(0, 0) += 0 * tau * b.psi_dot_M * b.psi_dot_M;", "super-twisting certificate without the perturbation"),
    ("controllers/higher_order_smc/super_twisting.cpp", "u1_ -= dt * p_.alpha * core::sgn(s);",
     "u1_ -= dt * p_.alpha * core::sgn(sigma);", "implicit super-twisting: sgn of the old sigma"),
    ("controllers/terminal_smc/terminal_chain.cpp", "p.gamma[0] * (p.gamma[0] - 1) * p.beta[0]",
     "p.gamma[0] * p.beta[0]", "(2.143) the e'^2 term of sigma0'' without (gamma0 - 1)"),
    ("controllers/adaptive_smc/edwards_shtessel.cpp", "k_ - dt * p_.rho * core::sgn(delta_)",
     "k_ + dt * p_.rho * core::sgn(delta_)", "(2.156) sign of the gain law"),
    ("controllers/constrained_smc/incremona.cpp", "return -p_.alpha * core::sgn(s2);   // (5.11)",
     "return -p_.alpha * core::sgn(s1);   // (5.11)", "(5.11) switching on sigma1"),
    ("controllers/constrained_smc/incremona.cpp", "const double stop = s2 * s2 / (2 * alpha_l(p));",
     "const double stop = s2 * s2 / (2 * alpha_h(p));", "S_I with alpha_h for alpha_l"),
    ("controllers/linear_smc/linear_smc.cpp", "for (long i = 0; i < l_.size(); ++i) unit_(i) = l_(i) * Psigma_(i) / (r + c * l_(i));",
     "for (long i = 0; i < l_.size(); ++i) unit_(i) = Psigma_(i) / (r + c * l_(i));", "implicit unit vector: nu without P2"),
    ("proofs_check/constrained_smc/csmc_bounds.cpp", "return {std::max(sigma_r_t1, sigma_r_t1 + sigma_c2),",
     "return {sigma_r_t1,", "(5.64) kappa without the constraint term"),
    ("controllers/linear_smc/integral_tracking.cpp", "zeta_.head(m) += dt * (w - y_);", "zeta_.head(m) -= dt * (w - y_);",
     "(2.46) sign of the integral state"),
    ("estimators/sliding_observers/levant_differentiator.cpp", "exponent_[k] = static_cast<double>(n - i) / (n + 1 - i);",
     "exponent_[k] = static_cast<double>(n - i) / (n + 2 - i);", "(2.186) power of the recursive error"),
    ("estimators/sliding_observers/levant_differentiator.cpp", "term *= tau / j;", "term *= tau;",
     "Taylor terms without the factorial"),
    ("estimators/sliding_observers/levant_differentiator.cpp", "z_[nn] -= tau * gain_[nn] * s;", "z_[nn] += tau * gain_[nn] * s;",
     "implicit (2.188) sign"),
    ("estimators/sliding_observers/utkin_observer.cpp", "stacked << L_, -MatrixXd::Identity(m, m);",
     "stacked << L_, MatrixXd::Identity(m, m);", "(2.161) G's output block sign"),
    ("estimators/sliding_observers/walcott_zak.cpp", "dx_.noalias() -= d_.G * ey_;", "dx_.noalias() += d_.G * ey_;",
     "(2.164) sign of the linear injection"),
    ("estimators/sliding_observers/edwards_spurgeon.cpp", "Gl_ = Tinv * gl * R_;", "Gl_ = Tinv * gl;",
     "(2.177) output rotation dropped"),
    ("estimators/sliding_observers/edwards_spurgeon.cpp", "xi_hat_.noalias() = fault_map_ * nu_;",
     "xi_hat_.noalias() = 0.5 * fault_map_ * nu_;", "(2.180) half the injection"),
    ("estimators/sliding_observers/barbot_observer.cpp", "eq_[k] = (eq_[k] + a * sw) / (1 + a);", "eq_[k] = sw;",
     "(2.203)-(2.205) read literally, no equivalent value"),
]


def run(cmd, timeout):
    return subprocess.run(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=timeout)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default="build/release")
    ap.add_argument("--only", default="")
    ap.add_argument("--json", default="out/mutation/result.json")
    args = ap.parse_args()
    chosen = [int(i) for i in args.only.split(",") if i] or range(len(MUTATIONS))
    results = []
    for i in chosen:
        path, old, new, what = MUTATIONS[i]
        file = os.path.join(ROOT, path)
        with open(file) as f:
            text = f.read()
        if text.count(old) != 1:
            print(f"[{i}] {path}: the original text occurs {text.count(old)} times: not applied", flush=True)
            results.append({"index": i, "file": path, "what": what, "outcome": "not applied"})
            continue
        start = time.time()
        try:
            with open(file, "w") as f:
                f.write(text.replace(old, new))
            build = run(["cmake", "--build", args.build, "-j", "2"], 1800)
            if build.returncode != 0:
                outcome, detail = "stillborn", build.stdout[-300:]
            else:
                test = run(["ctest", "--test-dir", args.build, "-LE", "slow", "-E", "install_moved_tree",
                            "-j", "2", "--stop-on-failure"], 1800)
                failed = [l.strip() for l in test.stdout.splitlines() if "***Failed" in l or "(Failed)" in l
                          or "***Exception" in l or "***Timeout" in l]
                outcome = "killed" if test.returncode != 0 else "survived"
                detail = failed[0] if failed else ""
        finally:
            with open(file, "w") as f:
                f.write(text)
        seconds = time.time() - start
        print(f"[{i}] {outcome:9} {seconds:6.0f} s  {path}: {what}  {detail}", flush=True)
        results.append({"index": i, "file": path, "what": what, "outcome": outcome, "detail": detail,
                        "seconds": round(seconds)})
    run(["cmake", "--build", args.build, "-j", "2"], 1800)   # the tree as it was
    applied = [r for r in results if r["outcome"] in ("killed", "survived")]
    killed = sum(r["outcome"] == "killed" for r in applied)
    score = killed / len(applied) if applied else 0.0
    print(f"killed {killed} of {len(applied)} ({100 * score:.0f} %); survivors: "
          + ", ".join(f"[{r['index']}] {r['what']}" for r in applied if r["outcome"] == "survived"))
    os.makedirs(os.path.dirname(os.path.join(ROOT, args.json)), exist_ok=True)
    with open(os.path.join(ROOT, args.json), "w") as f:
        json.dump({"killed": killed, "applied": len(applied), "score": score, "results": results}, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
