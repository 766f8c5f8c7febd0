#include "analysis/common/campaign_store.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <fstream>
#include <mutex>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/errors.hpp"

namespace smcv::analysis {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kLock = "campaign.lock";
constexpr const char* kManifest = "manifest.json";
constexpr const char* kRuns = "runs.jsonl";
constexpr const char* kSummary = "summary.json";

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

[[noreturn]] void bad_line(const std::string& where, const std::string& what) {
  throw core::InvalidParameter(fmt::format("{}: {} (a campaign line is only believed when it is whole and "
                                           "consistent; start over with --force)", where, what));
}

const char* type_name(json::value_t t) {
  switch (t) {
    case json::value_t::boolean: return "a boolean";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    default: return "a number";
  }
}

bool has_type(const json& v, json::value_t t) {
  if (t == json::value_t::number_float) return v.is_number() && std::isfinite(v.get<double>());
  return v.type() == t;
}

const json& member(const json& object, const char* key, json::value_t type, const std::string& where) {
  if (!object.contains(key)) bad_line(where, fmt::format("`{}` is missing", key));
  const json& v = object[key];
  if (!has_type(v, type))
    bad_line(where, fmt::format("`{}` = {} must be {}{}", key, v.dump(), type_name(type),
                                type == json::value_t::number_float ? " (finite)" : ""));
  return v;
}

// What a campaign directory is for must match: the manifest's study, seed, runs and versions. A merge
// (the lines of all shards, resumed as 1/1) may differ in the shard only.
void check_manifest(const fs::path& file, const json& ours) {
  if (!fs::exists(fs::symlink_status(file)))
    throw core::InvalidParameter(fmt::format("{}: missing: the runs beside it cannot be tied to this campaign "
                                             "(start over with --force)", file.string()));
  refuse_symlink(file, "--out");
  json theirs;
  try {
    theirs = json::parse(read_file(file));
  } catch (const std::exception& e) {
    throw core::InvalidParameter(fmt::format("{}: not a campaign manifest: {}", file.string(), e.what()));
  }
  if (!theirs.is_object())
    throw core::InvalidParameter(fmt::format("{}: not a campaign manifest (not a JSON object)", file.string()));
  std::vector<std::string> diffs;
  for (const char* key : {"study", "seed", "runs", "engine", "format_version", "suite_version", "id"})
    if (!theirs.contains(key) || theirs[key] != ours[key])
      diffs.push_back(fmt::format("{}: {} here, {} in the directory", key, ours[key].dump(),
                                  theirs.contains(key) ? theirs[key].dump() : "nothing"));
  const json shard = theirs.contains("shard") ? theirs["shard"] : json("nothing");
  if (shard != ours["shard"] && ours["shard"] != "1/1")
    diffs.push_back(fmt::format("shard: {} here, {} in the directory", ours["shard"].dump(), shard.dump()));
  if (!diffs.empty())
    throw core::InvalidParameter(fmt::format("--resume: {} belongs to another campaign ({})", file.string(),
                                             fmt::join(diffs, "; ")));
}

bool is_own_temporary(const std::string& name) {
  for (const char* f : {kManifest, kRuns, kSummary})
    if (name.rfind(fmt::format(".{}.tmp.", f), 0) == 0) return true;
  return false;
}

}  // namespace

void lock_campaign_dir(const fs::path& dir) {
  static std::mutex mutex;
  static std::map<std::string, int> held;   // open until the process ends: the lock goes with it
  const std::lock_guard<std::mutex> guard(mutex);
  const std::string key = fs::weakly_canonical(dir).string();
  if (held.count(key)) return;
  const fs::path file = dir / kLock;
  refuse_symlink(file, "--out");
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0)
    throw core::InvalidParameter(fmt::format("--out {}: cannot create the lock: {}", file.string(), std::strerror(errno)));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd);
    if (err != EWOULDBLOCK)
      throw core::InvalidParameter(fmt::format("--out {}: cannot lock: {}", file.string(), std::strerror(err)));
    std::string holder = read_file(file);
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == '\r')) holder.pop_back();
    throw core::InvalidParameter(fmt::format("--out {}: another process is writing this campaign ({}): wait for it "
                                             "to end, or choose another --out", dir.string(),
                                             holder.empty() ? "holder unknown" : holder));
  }
  char host[256] = "?";
  ::gethostname(host, sizeof host - 1);
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", &utc);
  const std::string text = fmt::format("process {} on {}, since {}\n", ::getpid(), host, stamp);
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size()))
    throw core::InvalidParameter(fmt::format("--out {}: cannot write the lock: {}", file.string(), std::strerror(errno)));
  held[key] = fd;
}

void validate_run_line(const json& line, const std::string& where, const std::string& campaign_id, int runs,
                       const std::vector<LineKey>& extra) {
  using T = json::value_t;
  if (!line.is_object()) bad_line(where, "not a JSON object");
  const json& campaign = member(line, "campaign", T::string, where);
  if (campaign != campaign_id)
    bad_line(where, fmt::format("a line of another campaign (campaign {}, this one {})", campaign.get<std::string>(),
                                campaign_id));
  const json& index = line.contains("index") ? line["index"] : json();
  const bool in_range = index.is_number_unsigned() ? index.get<std::uint64_t>() < static_cast<std::uint64_t>(runs)
                        : index.is_number_integer() && index.get<std::int64_t>() >= 0 && index.get<std::int64_t>() < runs;
  if (!in_range)
    bad_line(where, fmt::format("`index` = {} must be an integer in [0, {}) (the campaign's runs)",
                                line.contains("index") ? index.dump() : "missing", runs));
  const bool passed = member(line, "passed", T::boolean, where).get<bool>();
  const bool assumptions = member(line, "assumptions_hold", T::boolean, where).get<bool>();
  const json& verdicts = member(line, "verdicts", T::array, where);
  if (verdicts.empty()) bad_line(where, "`verdicts` is empty: a run that checked nothing");
  bool violated = false;
  for (std::size_t k = 0; k < verdicts.size(); ++k) {
    const std::string at = fmt::format("{}: verdicts[{}]", where, k);
    const json& v = verdicts[k];
    if (!v.is_object()) bad_line(at, "not a JSON object");
    member(v, "property", T::string, at);
    member(v, "unit", T::string, at);
    const std::string outcome = member(v, "outcome", T::string, at).get<std::string>();
    const double margin = member(v, "margin", T::number_float, at).get<double>();
    const double tol = member(v, "tolerance", T::number_float, at).get<double>();
    member(v, "tolerance_bound", T::number_float, at);
    if (!v.contains("worst_ratio") || !(v["worst_ratio"].is_null() || has_type(v["worst_ratio"], T::number_float)))
      bad_line(at, "`worst_ratio` must be a finite number or null");
    if (tol < 0) bad_line(at, fmt::format("`tolerance` = {} must be >= 0", tol));
    const bool checked = outcome == "holds" || outcome == "holds within tolerance" || outcome == "violated";
    if (!checked && outcome != "not applicable" && outcome != "assumption violated")
      bad_line(at, fmt::format("`outcome` = \"{}\" is not one of holds, holds within tolerance, violated, "
                               "assumption violated, not applicable", outcome));
    const bool consistent = outcome == "holds" ? margin >= 0
                            : outcome == "holds within tolerance" ? margin < 0 && margin >= -tol
                            : outcome == "violated" ? margin < 0
                            : true;
    if (!consistent)
      bad_line(at, fmt::format("`outcome` = \"{}\" contradicts `margin` = {} with `tolerance` = {} (holds: margin >= 0; "
                               "within tolerance: -tolerance <= margin < 0; violated: margin < 0)", outcome, margin, tol));
    if (checked && !assumptions)
      bad_line(at, fmt::format("`outcome` = \"{}\" in a run whose `assumptions_hold` is false", outcome));
    if (outcome == "assumption violated" && assumptions)
      bad_line(at, "`outcome` = \"assumption violated\" in a run whose `assumptions_hold` is true");
    violated |= outcome == "violated";
  }
  if (passed != (assumptions && !violated))
    bad_line(where, fmt::format("`passed` = {} contradicts its verdicts (passed: assumptions held and no verdict violated)",
                                passed));
  for (const auto& k : extra) member(line, k.name.c_str(), k.type, where);
}

CampaignStore::CampaignStore(const fs::path& dir, const json& manifest, int runs, bool resume, bool force,
                             std::vector<LineKey> extra)
    : dir_(dir) {
  make_output_dir(dir, "--out");
  lock_campaign_dir(dir);
  for (const char* name : {kManifest, kRuns, kSummary}) refuse_symlink(dir / name, "--out");
  const fs::path runs_file = dir / kRuns;
  for (const auto& e : fs::directory_iterator(dir))   // a killed writer's temporaries (we hold the lock)
    if (is_own_temporary(e.path().filename().string())) fs::remove(e.path());
  const bool begun = fs::exists(fs::symlink_status(dir / kManifest)) || fs::exists(fs::symlink_status(runs_file));
  if (resume && !begun) resume = false;   // killed before its manifest: nothing to lose, nothing to mix
  if (resume) {
    check_manifest(dir / kManifest, manifest);
    if (fs::exists(runs_file)) {
      std::vector<std::string> text;
      {
        std::ifstream in(runs_file);
        for (std::string line; std::getline(in, line);) text.push_back(line);
      }
      const bool torn = !text.empty() && !read_file(runs_file).ends_with('\n');
      std::map<int, std::size_t> line_of;
      for (std::size_t n = 0; n < text.size(); ++n) {
        if (text[n].empty()) continue;
        const std::string where = fmt::format("{}:{}", runs_file.string(), n + 1);
        json j;
        try {
          j = json::parse(text[n]);
        } catch (const std::exception&) {
          if (n + 1 == text.size() && torn) break;   // the last line of an interrupted write
          bad_line(where, "not a JSON line");
        }
        if (n + 1 == text.size() && torn) break;   // parsed, but its newline never came: done again
        validate_run_line(j, where, manifest["id"].get<std::string>(), runs, extra);
        const int index = j["index"].get<int>();
        if (const auto it = line_of.find(index); it != line_of.end())
          bad_line(where, fmt::format("run {} again (first on line {}): lines are never merged twice", index, it->second + 1));
        line_of[index] = n;
        done_[index] = std::move(j);
      }
      if (torn) finish(done_);   // without the torn line, before anything is appended
    }
  } else {
    std::vector<std::string> found;
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      if (name != kLock && !is_own_temporary(name)) found.push_back(name);
    }
    if (!found.empty() && !force) {
      if (begun)
        throw core::InvalidParameter(fmt::format("{}: a campaign is already there: --resume continues it, --force "
                                                 "starts over", (dir / kRuns).string()));
      throw core::InvalidParameter(fmt::format("--out {}: holds files that are not a campaign's ({}): choose a new or "
                                               "empty directory, or pass --force to write beside them",
                                               dir.string(), fmt::join(found, ", ")));
    }
    std::error_code ec;
    for (const char* name : {kRuns, kSummary}) fs::remove(dir / name, ec);
    write_text(dir / kManifest, manifest.dump(2) + "\n", "--out");
  }
  std::error_code ec;
  fs::remove(dir / kSummary, ec);   // the command writes the new one from the lines
  runs_ = std::make_unique<AppendFile>(runs_file, "--out");
}

void CampaignStore::append(const std::vector<json>& lines) {
  std::string text;
  for (const auto& l : lines) text += l.dump() + '\n';
  runs_->append(text);
}

void CampaignStore::finish(const std::map<int, json>& done) {
  std::string text;
  for (const auto& [index, j] : done) text += j.dump() + '\n';
  write_text(dir_ / kRuns, text, "--out");
}

std::vector<fs::path> campaign_files(const fs::path& dir) {
  return {dir / kLock, dir / kManifest, dir / kRuns, dir / kSummary};
}

}  // namespace smcv::analysis
