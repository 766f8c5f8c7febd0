#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include "analysis/cli/run.hpp"

#include "analysis/cli/scenario_dir.hpp"
#include "analysis/common/campaign_store.hpp"
#include "analysis/common/mpi_session.hpp"
#include "analysis/common/output_files.hpp"
#include "analysis/common/yaml_node.hpp"
#include "analysis/common/schema_docs.hpp"
#include "analysis/common/study.hpp"
#include "analysis/report/report.hpp"
#include "core/errors.hpp"

namespace smcv::cli {

namespace {

// The most worker threads a command starts (far above a machine's cores: a typo, not a request).
constexpr int kMaxThreads = 1024;

// --shard K/N into the campaign options (checked with the other campaign options): K and N decimal
// integers without sign, spaces or anything after them.
void parse_shard(const std::string& shard, analysis::CampaignOptions& o) {
  if (shard.empty()) return;
  static const std::regex form("([1-9][0-9]{0,8})/([1-9][0-9]{0,8})");
  std::smatch m;
  if (!std::regex_match(shard, m, form))
    throw core::InvalidParameter(fmt::format("--shard '{}': expected K/N, two integers from 1 (K <= N)", shard));
  o.shard_index = std::stoi(m[1]) - 1;
  o.shard_count = std::stoi(m[2]);
}

// --seed: an exact decimal integer in the range campaign.seed allows (no sign: -1 is not 2^64 - 1).
std::optional<unsigned long long> parse_seed(const std::string& text) {
  if (text.empty()) return std::nullopt;
  static const std::regex digits("[0-9]{1,16}");
  if (!std::regex_match(text, digits) || std::stoull(text) > static_cast<unsigned long long>(analysis::kMaxSeed))
    throw core::InvalidParameter(fmt::format("--seed '{}': must be an integer in [0, {}] (the range of campaign.seed)",
                                             text, analysis::kMaxSeed));
  return std::stoull(text);
}

// --max-memory: a positive number of bytes, optionally with K, M or G (powers of 1024).
double parse_memory(const std::string& text) {
  if (text.empty()) return 0;
  static const std::regex form("([0-9]{1,12}(\\.[0-9]{1,6})?)([KMG]?)");
  std::smatch m;
  if (!std::regex_match(text, m, form) || std::stod(m[1]) <= 0)
    throw core::InvalidParameter(fmt::format("--max-memory '{}': expected a positive number of bytes, optionally with K, M "
                                             "or G (e.g. 4G)", text));
  const std::string unit = m[3];
  return std::stod(m[1]) * (unit == "G" ? 1073741824.0 : unit == "M" ? 1048576.0 : unit == "K" ? 1024.0 : 1.0);
}

// A path as the collision checks compare it: absolute, with `.`, `..` and existing links resolved.
std::filesystem::path resolved(const std::string& path) {
  return std::filesystem::weakly_canonical(std::filesystem::absolute(path));
}

// No output may be an input or another output (`bounds X --json X` would overwrite its scenario,
// `--junit DIR/manifest.json` a campaign's manifest). `outputs` and `inputs` are (option, path) pairs.
void require_distinct(const std::vector<std::pair<std::string, std::filesystem::path>>& outputs,
                      const std::vector<std::pair<std::string, std::filesystem::path>>& inputs) {
  for (std::size_t a = 0; a < outputs.size(); ++a) {
    const auto out = resolved(outputs[a].second);
    for (const auto& [what, in] : inputs)
      if (resolved(in) == out)
        throw core::InvalidParameter(fmt::format("{} {}: is the input {} ({}): an output never replaces an input",
                                                 outputs[a].first, outputs[a].second.string(), in.string(), what));
    for (std::size_t b = a + 1; b < outputs.size(); ++b)
      if (resolved(outputs[b].second) == out)
        throw core::InvalidParameter(fmt::format("{} {} and {} {}: the same file: each output needs its own path",
                                                 outputs[a].first, outputs[a].second.string(), outputs[b].first,
                                                 outputs[b].second.string()));
  }
}

// A command-line error as one line naming what is wrong: an unknown subcommand or option with the
// nearest one (did-you-mean), else CLI11's own message and where the help is.
std::string command_line_error(const CLI::App& app, const CLI::ParseError& e, int argc, char** argv) {
  std::set<std::string> subcommands;
  for (const auto* sub : app.get_subcommands([](const CLI::App*) { return true; })) subcommands.insert(sub->get_name());
  const std::string list = fmt::format("subcommands: {} (smcverify SUBCOMMAND --help)", fmt::join(subcommands, ", "));
  if (argc < 2) return "a subcommand is required; " + list;
  const std::string first = argv[1];
  if (first.empty() || first[0] != '-') {
    if (!subcommands.count(first)) {
      const std::string near = analysis::nearest_key(first, subcommands);
      return fmt::format("'{}' is not a subcommand{}; {}", first, near.empty() ? "" : fmt::format(", did you mean `{}`?", near),
                         list);
    }
    const CLI::App* sub = app.get_subcommand(first);
    std::set<std::string> options;
    for (const auto* opt : sub->get_options())
      for (const auto& name : opt->get_lnames()) options.insert("--" + name);
    for (int i = 2; i < argc; ++i) {
      const std::string arg = argv[i];
      const std::string flag = arg.substr(0, arg.find('='));
      if (flag.size() > 2 && flag.rfind("--", 0) == 0 && !options.count(flag)) {
        const std::string near = analysis::nearest_key(flag, options);
        return fmt::format("{} {}: unknown option{} (smcverify {} --help lists them)", first, flag,
                           near.empty() ? "" : fmt::format(", did you mean `{}`?", near), first);
      }
    }
    return fmt::format("{}: {} (smcverify {} --help)", first, e.what(), first);
  }
  return fmt::format("{}; {}", e.what(), list);
}

}  // namespace

int run(int argc, char** argv, const analysis::Registry& registry) {
  analysis::MpiSession mpi(argc, argv);   // under mpirun / srun: campaigns across ranks (mpi_session.hpp)
  CLI::App app{"smcverify: sliding mode control, bounds certified and verified"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("smcverify ") + SMCV_VERSION);
  analysis::BoundsArgs bo;
  analysis::SimulateArgs so;
  analysis::VerifyArgs vo;
  analysis::TuneArgs to;
  analysis::CompareArgs co;
  analysis::FalsifyArgs fo;
  analysis::ReachArgs ro;
  analysis::DesignArgs dso;
  analysis::BenchArgs beo;
  std::string shard, verify_seed, falsify_seed, design_seed, max_memory, out_dir = "out/report", scenario_dir, report_junit;
  std::vector<std::string> scenarios;
  bool quiet = false;
  int report_runs = 32;
  long long report_max_steps = analysis::kDefaultMaxSteps;
  analysis::Engine report_engine = analysis::Engine::kBatched;
  const char* unsafe_help = "safety scenarios: run although b violates (5.228) (negative control)";
  const char* b_help = "safety scenarios: stop-zone size b [m] instead of the scenario's safety.b_m";
  const char* steps_help = "largest number of sampling steps one simulated run may take";
  const char* coarse_help = "run although a check's discretization tolerance exceeds the bound it checks at this dt";

  auto* bounds = app.add_subcommand("bounds", "theorem bounds only, no simulation");
  bounds->add_option("scenario", bo.scenario, "scenario YAML")->required();
  bounds->add_option("--json", bo.json, "write JSON to FILE ('-' for stdout)");
  bounds->add_flag("--allow-unsafe", bo.allow_unsafe, unsafe_help);
  bounds->add_option("--b-m", bo.b_m, b_help);

  auto* simulate = app.add_subcommand("simulate", "one run, its trace and its verdicts");
  simulate->add_option("scenario", so.scenario, "scenario YAML")->required();
  simulate->add_option("--json", so.json, "write JSON to FILE ('-' for stdout)");
  simulate->add_option("--csv", so.csv, "write the trace as CSV");
  simulate->add_flag("--allow-unsafe", so.allow_unsafe, unsafe_help);
  simulate->add_option("--b-m", so.b_m, b_help);
  simulate->add_option("--max-steps", so.max_steps, steps_help)->check(CLI::PositiveNumber);
  simulate->add_flag("--accept-coarse-dt", so.accept_coarse_dt, coarse_help);

  auto* verify = app.add_subcommand("verify", "Monte-Carlo campaign against the bounds");
  verify->add_option("scenario", vo.scenario, "scenario YAML")->required();
  verify->add_option("--runs", vo.campaign.runs, "number of runs")->required();
  verify->add_option("--threads", vo.campaign.threads, "worker threads")->check(CLI::Range(1, kMaxThreads));
  verify->add_option("--seed", verify_seed, "campaign seed (default: the scenario's campaign.seed)");
  verify->add_option("--shard", shard, "K/N, K counted from 1: the runs k with k mod N = K - 1");
  verify->add_option("--out", vo.campaign.out_dir, "directory for runs.jsonl and summary.json");
  verify->add_flag("--resume", vo.campaign.resume, "continue the campaign of DIR (its manifest must match)");
  verify->add_flag("--force", vo.campaign.force, "start over although DIR holds a campaign");
  verify->add_option("--json", vo.json, "write the summary JSON to FILE ('-' for stdout)");
  verify->add_option("--junit", vo.junit, "write JUnit XML to FILE (one test case per claim or property)");
  verify->add_flag("--quiet", quiet, "no progress on stderr");
  verify->add_flag("--allow-unchecked", vo.allow_unchecked,
                   "exit by the other claims although a claim was checked by no run (it is still listed as not checked)");
  verify->add_flag("--allow-unsafe", vo.allow_unsafe, unsafe_help);
  verify->add_option("--b-m", vo.b_m, b_help);
  verify->add_option("--max-steps", vo.max_steps, steps_help)->check(CLI::PositiveNumber);
  verify->add_flag("--accept-coarse-dt", vo.accept_coarse_dt, coarse_help);

  const std::map<std::string, analysis::Engine> engines{{"batched", analysis::Engine::kBatched},
                                                        {"scalar", analysis::Engine::kScalar}};
  const char* engine_help = "robot campaigns: batched (SIMD lanes, the default) or scalar (one run at a time)";
  verify->add_option("--engine", vo.campaign.engine, engine_help)->transform(CLI::CheckedTransformer(engines));

  auto* tune = app.add_subcommand("tune", "Chapter 3: train EKF, SVSF and the combined filter, then test them");
  tune->add_option("scenario", to.scenario, "filter study YAML (scenarios/cstr_filters.yaml)")->required();
  tune->add_option("--budget", to.budget, "evaluations per filter and training model (default: the scenario's)");
  tune->add_option("--threads", to.threads, "worker threads")->check(CLI::Range(1, kMaxThreads));
  tune->add_option("--noise-reading", to.noise_reading, "stated: sigma_CA of (3.104); alt: noise.alt_sigma_CA_mol_l");
  tune->add_option("--json", to.json, "write JSON to FILE ('-' for stdout)");
  tune->add_flag("--quiet", quiet, "no progress on stderr");
  tune->add_option("--max-steps", to.max_steps, steps_help)->check(CLI::PositiveNumber);

  auto* compare = app.add_subcommand("compare", "Chapter 4: every controller of the scenario on the same plant and references");
  compare->add_option("scenario", co.scenario, "model-free study YAML (scenarios/three_tank.yaml)")->required();
  compare->add_option("--threads", co.threads, "worker threads (one controller each)")->check(CLI::Range(1, kMaxThreads));
  compare->add_option("--json", co.json, "write JSON to FILE ('-' for stdout)");
  compare->add_flag("--quiet", quiet, "no progress on stderr");
  compare->add_option("--max-steps", co.max_steps, steps_help)->check(CLI::PositiveNumber);

  auto* falsify = app.add_subcommand("falsify", "search the campaign box for the run closest to breaking a claim (NLopt), beside as many random runs");
  falsify->add_option("scenario", fo.scenario, "scenario YAML")->required();
  falsify->add_option("--budget", fo.budget, "simulations of the search (and of the Monte-Carlo comparison)")->required();
  falsify->add_option("--seed", falsify_seed, "the search's and the random runs' seed (default: the scenario's campaign.seed)");
  falsify->add_option("--algorithm", fo.algorithm, "NLopt global algorithm: isres, crs2, direct_l, esch");
  falsify->add_option("--json", fo.json, "write JSON to FILE ('-' for stdout)");
  falsify->add_flag("--quiet", quiet, "no progress on stderr");
  falsify->add_flag("--allow-unsafe", fo.allow_unsafe, "safety scenarios: search although b violates (5.228) (negative control)");
  falsify->add_option("--b-m", fo.b_m, b_help);
  falsify->add_option("--max-steps", fo.max_steps, steps_help)->check(CLI::PositiveNumber);
  falsify->add_flag("--accept-coarse-dt", fo.accept_coarse_dt, coarse_help);

  auto* reach = app.add_subcommand("reach", "interval reachability of the sampled loop: prove the constraint for every admissible disturbance");
  reach->add_option("scenario", ro.scenario, "siso_csmc scenario YAML")->required();
  reach->add_option("--steps", ro.steps, "horizon in sampling steps (default: the scenario's simulation.steps)");
  reach->add_option("--json", ro.json, "write JSON to FILE ('-' for stdout)");
  reach->add_flag("--quiet", quiet, "no progress on stderr");
  reach->add_option("--max-memory", max_memory, "refuse a reach whose pavings may need more (bytes, or with K, M, G; "
                    "default: a quarter of this machine's memory)");
  reach->add_flag("--allow-unsafe", ro.allow_unsafe, "run although the plant's bounds exceed the law's (5.34) (a variant the claims do not cover)");

  auto* design = app.add_subcommand("design", "search the controller's parameters for the smallest certified tf or er_M (plant studies)");
  design->add_option("scenario", dso.scenario, "scenario YAML of a plant study (kind: plant, or a C++ plant's)")->required();
  design->add_option("--minimize", dso.minimize, "tf (5.121) or er_M (5.118): the certified upper end minimized");
  design->add_option("--budget", dso.budget, "candidates the search evaluates (default 300)");
  design->add_option("--seed", design_seed, "the search's and the confirming campaign's seed (default: the scenario's campaign.seed)");
  design->add_option("--confirm-runs", dso.confirm_runs, "runs of the campaign that confirms the best candidate");
  design->add_option("--out", dso.out, "write the scenario with the designed parameters to FILE");
  design->add_option("--json", dso.json, "write JSON to FILE ('-' for stdout)");
  design->add_flag("--quiet", quiet, "no progress on stderr");
  design->add_option("--max-steps", dso.max_steps, steps_help)->check(CLI::PositiveNumber);
  auto* bench = app.add_subcommand("bench", "time the scenario's controller step, closed-loop step and campaign run-step with its own parameters (Google Benchmark)");
  bench->add_option("scenario", beo.scenario, "scenario YAML (constrained_smc, hrc_safety, siso_csmc, plant studies)")->required();
  bench->add_option("--repetitions", beo.repetitions, "repetitions the median and spread are taken over (default 5)");
  bench->add_option("--min-time", beo.min_time_s, "seconds each repetition runs at least (default 0.1)");
  bench->add_option("--json", beo.json, "write JSON to FILE ('-' for stdout)");
  bench->add_flag("--quiet", quiet, "no progress on stderr");
  bench->add_option("--max-steps", beo.max_steps, steps_help)->check(CLI::PositiveNumber);

  auto* report = app.add_subcommand("report", "bounds, simulations and campaigns as a report");
  report->add_option("scenarios", scenarios, "scenario YAMLs (default: the built-in ones)");
  report->add_option("--out", out_dir, "output directory");
  report->add_option("--runs", report_runs, "campaign runs per scenario");
  report->add_option("--scenarios", scenario_dir, "folder of the built-in scenarios (default: beside the executable)");
  report->add_flag("--quiet", quiet, "no progress on stderr");
  report->add_option("--junit", report_junit, "also write JUnit XML to FILE (each section's campaign properties and checks)");
  report->add_option("--max-steps", report_max_steps, steps_help)->check(CLI::PositiveNumber);
  report->add_option("--engine", report_engine, engine_help)->transform(CLI::CheckedTransformer(engines));

  std::string schema_kind;
  bool schema_markdown = false, schema_kinds = false;
  auto* schema = app.add_subcommand("schema", "the scenario keys of a study, as a JSON Schema (or the Markdown reference)");
  schema->add_option("kind", schema_kind, "the study's kind (the `kind:` of its scenario files)");
  schema->add_flag("--markdown", schema_markdown, "the scenario reference page (docs/scenarios/KIND.md) instead");
  schema->add_flag("--kinds", schema_kinds, "list the kinds, one per line");

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {   // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {   // bad command line: bad input like any other (exit 2)
    std::cerr << "smcverify: invalid input: " << command_line_error(app, e, argc, argv) << "\n";
    return 2;
  }
  for (analysis::CommonArgs* c : std::initializer_list<analysis::CommonArgs*>{&bo, &so, &vo, &to, &co, &fo, &ro, &dso, &beo})
    c->progress = !quiet;
  vo.campaign.progress = !quiet;
  int code = 3;
  try {
    vo.seed = parse_seed(verify_seed);
    fo.seed = parse_seed(falsify_seed);
    dso.seed = parse_seed(design_seed);
    ro.max_memory_bytes = parse_memory(max_memory);
    for (auto* sub : app.get_subcommands())
      for (const auto* opt : sub->get_options())
        if (opt->count() > 0 && opt->get_type_size() != 0 && !opt->results().empty() && opt->results().front().empty())
          throw core::InvalidParameter(fmt::format("{}: an empty value (a path or a value is needed)", opt->get_name()));
    if (*verify && vo.campaign.resume && vo.campaign.out_dir.empty())
      throw core::InvalidParameter("--resume: needs --out DIR (the campaign directory to continue)");
    if (*verify && vo.campaign.resume && vo.campaign.force)
      throw core::InvalidParameter("--resume and --force: choose one (continue, or start over)");
    if (analysis::mpi_size() > 1 && !*verify && !*tune)
      throw core::InvalidParameter("under mpirun / srun only `smcverify verify` and `smcverify tune` distribute their "
                                   "work over the ranks");
    // The subcommand's scenario and outputs: no output may be an input or another output.
    std::vector<std::pair<std::string, std::filesystem::path>> outputs, inputs;
    auto output = [&](const char* what, const std::string& path) {
      if (!path.empty() && path != "-") outputs.emplace_back(what, path);
    };
    for (const auto& [sub, args] : std::initializer_list<std::pair<CLI::App*, const analysis::CommonArgs*>>{
             {bounds, &bo}, {simulate, &so}, {verify, &vo}, {tune, &to}, {compare, &co}, {falsify, &fo}, {reach, &ro}, {design, &dso}, {bench, &beo}})
      if (*sub) {
        output("--json", args->json);
        inputs.emplace_back("scenario", args->scenario);
      }
    if (*simulate) output("--csv", so.csv);
    if (*design) output("--out", dso.out);
    if (*verify) output("--junit", vo.junit);
    if (*report) output("--junit", report_junit);
    for (const auto& f : scenarios) inputs.emplace_back("scenario", f);
    if (*verify && !vo.campaign.out_dir.empty())
      for (const auto& f : analysis::campaign_files(vo.campaign.out_dir)) output("--out", f.string());
    if (*report)
      for (const char* f : {"report.json", "report.md", "index.html"}) output("--out", (std::filesystem::path(out_dir) / f).string());
    require_distinct(outputs, inputs);
    if (*schema && schema_kinds) {
      std::string kinds;
      for (const auto& st : registry.all()) kinds += st.kind + "\n";
      analysis::write_stdout(kinds);
      code = 0;
    } else if (*schema) {
      if (schema_kind.empty()) throw core::InvalidParameter("schema: needs a KIND (smcverify schema --kinds lists them)");
      const analysis::Study& st = registry.of_kind(schema_kind);
      analysis::write_stdout(schema_markdown
                                 ? analysis::schema::markdown(st.schema(), st.kind, st.title, st.builtin_scenarios)
                                 : analysis::schema::json_schema(st.schema(), st.kind).dump(2) + "\n");
      code = 0;
    }
    if (*report) {
      const std::string dir = scenarios.empty() ? analysis::builtin_scenario_dir(scenario_dir) : scenario_dir;
      code = analysis::write_report(registry, scenarios, out_dir, report_runs, !quiet, dir, report_max_steps, report_junit, report_engine);
    }
    // The study of the scenario's kind runs the subcommand, or names the ones it supports.
    auto run = [&registry](const auto& args, auto handler, const char* name) {
      const analysis::Study& st = registry.of_file(args.scenario);
      return st.command(st.*handler, name)(args);
    };
    if (*bounds) code = run(bo, &analysis::Study::bounds, "bounds");
    if (*simulate) code = run(so, &analysis::Study::simulate, "simulate");
    if (*verify) {
      parse_shard(shard, vo.campaign);
      code = run(vo, &analysis::Study::verify, "verify");
    }
    if (*tune) code = run(to, &analysis::Study::tune, "tune");
    if (*compare) code = run(co, &analysis::Study::compare, "compare");
    if (*falsify) code = run(fo, &analysis::Study::falsify, "falsify");
    if (*reach) code = run(ro, &analysis::Study::reach, "reach");
    if (*design) code = run(dso, &analysis::Study::design, "design");
    if (*bench) code = run(beo, &analysis::Study::bench, "bench");
    analysis::write_stdout("");   // everything printed reached standard output, or exit 2 naming it
    return code;
  } catch (const analysis::MpiWorkerFinished&) {   // an MPI worker whose chunks are done: rank 0 reports
    return 0;
  } catch (const core::InvalidParameter& e) {
    std::cerr << "smcverify: invalid input: " << e.what() << "\n";
    analysis::mpi_abort(2);
    return 2;
  } catch (const YAML::Exception& e) {   // a reader that missed a type check still names the position
    std::cerr << "smcverify: invalid input: scenario YAML: " << e.what() << "\n";
    analysis::mpi_abort(2);
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "smcverify: internal error: " << e.what() << "\n";
    analysis::mpi_abort(3);
    return 3;
  }
  return code;
}

}  // namespace smcv::cli
