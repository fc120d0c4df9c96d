// Tests: tests/sim/app/runner_test.cc, reliability_test.cc, hostile_names_test.cc and
//  signals_test.cc (folders are what a run writes).
#include "sim/app/result_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>

#include "common/config_error.h"
#include "common/files.h"
#include "sim/report/plot.h"
#include "sim/report/record.h"

namespace hexbench::sim {
namespace {

namespace fs = std::filesystem;

constexpr const char* kLockName = ".hexbench.lock";
constexpr const char* kStagingPrefix = ".staging.";
// Bytes kept for the name of a file inside a result folder (a table's CSV, its temporary name).
constexpr std::size_t kResultFileNameRoom = 96;

constexpr const char* kMarkerHeader = "written by hexbench: scenario ";

// The first line of a marker and the files it lists; nothing when `marker` is not a regular
// file (a symlink or folder named like it is not hexbench's) or does not begin with the header.
std::optional<std::vector<std::string>> readMarker(const fs::path& marker, std::string& scenario) {
  std::error_code error;
  if (!fs::is_regular_file(fs::symlink_status(marker, error)) || fs::file_size(marker, error) > (1u << 20)) return std::nullopt;
  std::istringstream lines(readFile(marker.string()).value_or(""));
  std::string first;
  if (!std::getline(lines, first) || first.rfind(kMarkerHeader, 0) != 0) return std::nullopt;
  scenario = first.substr(std::strlen(kMarkerHeader));
  std::vector<std::string> files;
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) files.push_back(line);
  return files;
}

// A folder hexbench wrote for `scenario`: its marker names the scenario, or (written before
// there was a marker) a record.json of hexbench's own names it. Then `foreign` is the first
// entry in it that hexbench did not write (a file the marker does not list, any folder or
// link), empty when there is none.
bool writtenByHexbench(const fs::path& folder, const std::string& scenario, std::string* foreign = nullptr) {
  std::error_code error;
  if (!fs::is_directory(fs::symlink_status(folder, error))) return false;
  std::string named;
  std::optional<std::vector<std::string>> listed = readMarker(folder / kResultMarker, named);
  if (listed && named != scenario) return false;
  // A marker that is not one (a symlink, a folder, other text) makes the folder not hexbench's;
  // only a folder without any marker may be one from before there were markers.
  if (!listed && fs::exists(fs::symlink_status(folder / kResultMarker, error))) return false;
  // Without a marker, or with one from before the file list, the folder's own record.json says
  // what hexbench wrote: a folder whose marker went missing (`cp dir/* ...` skips dot files)
  // loses only the files its record names, and anything else in it is the user's.
  std::vector<std::string> named_by_record;
  if (!listed || listed->empty()) {
    // A marker from before the file list makes the folder hexbench's; without a record of its
    // own that names its files, every file in it but the marker is then the user's.
    const bool marked = listed.has_value();
    listed = std::vector<std::string>();
    const Json record = fs::is_regular_file(fs::symlink_status(folder / "record.json", error))
                            ? Json::parse(readFile((folder / "record.json").string()).value_or(""), nullptr, false)
                            : Json();
    const auto versions = record.is_object() ? record.find("versions") : record.end();
    const auto name = record.is_object() ? record.find("scenario") : record.end();
    const bool recorded = record.is_object() && versions != record.end() && versions->is_object() &&
                          versions->find("hexbench") != versions->end() && name != record.end() && *name == scenario;
    if (!recorded && !marked) return false;
    if (recorded) named_by_record = {"record.json", "report.md"};
    if (!recorded) {
      // names nothing
    } else if (const auto files = record.find("files"); files != record.end() && files->is_array()) {
      for (const Json& f : *files)
        if (f.is_string()) named_by_record.push_back(f.get<std::string>());
    } else if (const auto tables = record.find("tables"); tables != record.end() && tables->is_array()) {
      // A record from before the file list names its tables (not its plots).
      for (const Json& t : *tables)
        if (t.is_object() && t.contains("name") && t["name"].is_string()) named_by_record.push_back(t["name"].get<std::string>() + ".csv");
    }
    listed = named_by_record;
  }
  if (foreign == nullptr) return true;
  foreign->clear();
  for (const auto& entry : fs::directory_iterator(folder, error)) {
    const std::string name = entry.path().filename().string();
    std::error_code entry_error;
    const bool ours = fs::is_regular_file(entry.symlink_status(entry_error)) &&
                      (name == kResultMarker || std::find(listed->begin(), listed->end(), name) != listed->end());
    if (!ours) {
      *foreign = name;
      break;
    }
  }
  if (error) *foreign = "(unreadable: " + error.message() + ")";
  return true;
}

// Removes a folder of hexbench's with its marker last, so that a run killed halfway leaves a
// folder the next run still recognises (a folder of results without its marker would be
// nobody's). Returns false, with `error` set, when something could not be removed.
bool removeResultFolder(const fs::path& folder, std::error_code& error) {
  error.clear();
  for (const auto& entry : fs::directory_iterator(folder, error)) {
    if (entry.path().filename() == kResultMarker) continue;
    std::error_code entry_error;
    if (fs::remove_all(entry.path(), entry_error) == static_cast<std::uintmax_t>(-1)) error = entry_error;
  }
  if (error) return false;
  fs::remove(folder / kResultMarker, error);
  if (error) return false;
  fs::remove(folder, error);
  return !error;
}

// A staging folder a run left, recognised by all of: its name as write() makes it
// (.staging.<scenario>.<16 hex digits>); a marker of hexbench's, whichever scenario it names, or,
// for a run killed between creating the folder and renaming its marker into place, nothing but
// the marker's temporary file (common/files.h names it ".<name>.tmp<pid>"); and nothing in it but
// what the marker lists, temporary files and a listed plot's gnuplot files (<plot>.dat, .gp). A
// folder the user named so, or one holding a file of theirs, is left alone.
bool stagingOfHexbench(const fs::path& folder) {
  std::error_code error;
  const std::string name = folder.filename().string();
  const std::size_t dot = name.rfind('.');
  if (name.rfind(kStagingPrefix, 0) != 0 || dot == std::string::npos || dot <= std::strlen(kStagingPrefix) ||
      name.size() - dot - 1 != 16 || name.find_first_not_of("0123456789abcdef", dot + 1) != std::string::npos)
    return false;
  if (!fs::is_directory(fs::symlink_status(folder, error))) return false;
  std::string scenario;
  const std::optional<std::vector<std::string>> listed = readMarker(folder / kResultMarker, scenario);
  const std::string temporary = std::string(".") + kResultMarker + ".tmp";
  for (const auto& entry : fs::directory_iterator(folder, error)) {
    const std::string file = entry.path().filename().string();
    std::error_code entry_error;
    if (!fs::is_regular_file(entry.symlink_status(entry_error))) return false;
    if (!listed) {
      if (file.rfind(temporary, 0) != 0) return false;
      continue;
    }
    const auto isListed = [&](const std::string& f) { return std::find(listed->begin(), listed->end(), f) != listed->end(); };
    const std::string stem = entry.path().stem().string(), ext = entry.path().extension().string();
    const bool ours = file == kResultMarker || isListed(file) || (file[0] == '.' && file.find(".tmp") != std::string::npos) ||
                      ((ext == ".dat" || ext == ".gp") && isListed(stem + ".png"));
    if (!ours) return false;
  }
  return !error;
}

// Makes what was written into `folder` durable before it is swapped in.
void syncFolder(const fs::path& folder) {
  const int fd = open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0 || fsync(fd) != 0) {
    const std::string reason = std::strerror(errno);
    if (fd >= 0) close(fd);
    throw std::runtime_error("cannot flush " + folder.string() + " to disk: " + reason);
  }
  close(fd);
}

std::string randomSuffix() {
  std::random_device device;
  char text[24];
  std::snprintf(text, sizeof text, "%08x%08x", device(), device());
  return text;
}

}  // namespace

std::vector<std::string> resultFileNames(const ResultSet& results) {
  std::vector<std::string> names{"report.md", "record.json"};
  for (const ResultTable& t : results.tables) names.push_back(t.name + ".csv");
  for (const Plot& p : results.plots) names.insert(names.end(), {p.name + ".png", p.name + ".svg"});
  for (const TextFile& f : results.files) names.push_back(f.name);
  return names;
}

bool isReservedResultName(const std::string& name) {
  return name == "golden" || name == "index.html" || name.empty() || name[0] == '.' || name.find('/') != std::string::npos;
}

bool isReservedScenarioName(const std::string& name) {
  if (isReservedResultName(name)) return true;
  const auto endsWith = [&](const std::string& tail) {
    return name.size() > tail.size() && name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
  };
  if (endsWith(".slurm") || endsWith(".shards")) return true;
  // <scenario>.shard-K-of-N
  const std::size_t at = name.rfind(".shard-");
  if (at == std::string::npos || at == 0) return false;
  const std::string rest = name.substr(at + 7);
  const std::size_t of = rest.find("-of-");
  const auto digits = [](const std::string& t) { return !t.empty() && t.find_first_not_of("0123456789") == std::string::npos; };
  return of != std::string::npos && digits(rest.substr(0, of)) && digits(rest.substr(of + 4));
}

namespace {

// The result or reference folder of hexbench's that holds `out` (or is it), or nothing: a run
// replaces a result folder as a whole, so an output folder inside one would be deleted by the
// next run of that scenario, and its results would make the folder look foreign meanwhile.
std::optional<fs::path> insideResultFolder(const std::string& out) {
  std::error_code error;
  const fs::path absolute = fs::absolute(out, error).lexically_normal();
  for (fs::path folder = absolute; !folder.empty(); folder = folder.parent_path()) {
    std::string scenario;
    if (readMarker(folder / kResultMarker, scenario)) return folder;
    // A result folder that lost its marker: its record.json of hexbench's names its scenario.
    if (fs::is_regular_file(fs::symlink_status(folder / "record.json", error)) &&
        writtenByHexbench(folder, folder.filename().string()))
      return folder;
    if (fs::is_regular_file(fs::symlink_status(folder / ".hexbench-golden", error))) return folder;
    if (folder == folder.root_path()) break;
  }
  return std::nullopt;
}

void refuseInsideResultFolder(const std::string& out) {
  if (const std::optional<fs::path> folder = insideResultFolder(out))
    throw ConfigError({{out, 0, 0, "--out", out,
                        "lies inside " + folder->string() +
                            ", a folder hexbench writes and replaces as a whole; choose an output folder outside it"}});
}

}  // namespace

OutputFolder::OutputFolder(std::string path, bool (*cancelled)()) : path_(std::move(path)) {
  std::error_code error;
  refuseInsideResultFolder(path_);
  const bool created_folder = fs::create_directories(path_, error);
  if (!fs::is_directory(path_)) {
    throw ConfigError({{path_, 0, 0, "", "", "cannot be used as the output folder" +
                                                 (error ? ": " + error.message() : std::string(": not a folder"))}});
  }
  try {
    // A folder this run cannot write into is the user's choice of --out, said before anything
    // (the lock, a staging folder) is attempted.
    if (access(path_.c_str(), W_OK | X_OK) != 0)
      throw ConfigError({{path_, 0, 0, "--out", path_,
                          std::string("cannot be written (") + std::strerror(errno) + "): choose an output folder you can write"}});
    takeLock(cancelled);
  } catch (...) {
    if (created_folder) fs::remove(path_, error);  // the folder this run made, if still empty
    throw;
  }
  // With the lock held, a staging folder of ours belongs to a run that died.
  for (const auto& entry : fs::directory_iterator(path_, error)) {
    const std::string name = entry.path().filename().string();
    std::error_code remove_error;
    if (name.rfind(kStagingPrefix, 0) == 0 && stagingOfHexbench(entry.path()) &&
        !removeResultFolder(entry.path(), remove_error))
      std::cerr << "hexbench: cannot remove " << entry.path().string() << ", left by an earlier run: "
                << remove_error.message() << "\n";
    // The temporary file of an index a killed run was writing.
    if (isAtomicWriteTemporary(name, "index.html") && fs::is_regular_file(entry.symlink_status(remove_error)))
      fs::remove(entry.path(), remove_error);
  }
}

// The lock file holds the pid of the run that holds it ("pid N"), for the message of a run that
// waits. It is opened without following a link and must be a regular file that is empty or holds
// such a line; after the lock is taken, the name must still be that file (a run that created the
// file removes it when it ends, while it holds the lock).
void OutputFolder::takeLock(bool (*cancelled)()) {
  const std::string lock = (fs::path(path_) / kLockName).string();
  const auto refuse = [&](const std::string& why) { throw ConfigError({{lock, 0, 0, "", "", why}}); };
  for (int attempt = 0;; ++attempt) {
    if (attempt == 100) refuse("cannot be opened as the run lock: it keeps vanishing (another program removes it?)");
    if (cancelled != nullptr && cancelled()) throw StoppedWaiting("stopped while waiting for the run lock " + lock);
    created_lock_ = false;
    lock_fd_ = open(lock.c_str(), O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0644);
    if (lock_fd_ >= 0) created_lock_ = true;
    else if (errno == EEXIST) lock_fd_ = open(lock.c_str(), O_RDWR | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (lock_fd_ < 0) {
      if (errno == ELOOP) refuse("is a symbolic link, not hexbench's run lock; remove it");
      if (errno == ENOENT) {  // the lock file, or the folder, removed meanwhile by a run that made it
        std::error_code error;
        fs::create_directories(path_, error);
        continue;
      }
      refuse(std::string("cannot open the run lock: ") + std::strerror(errno));
    }
    struct stat opened {};
    if (fstat(lock_fd_, &opened) != 0 || !S_ISREG(opened.st_mode)) {
      close(lock_fd_);
      lock_fd_ = -1;
      refuse("is not a regular file, so it is not hexbench's run lock; remove it");
    }
    if (flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
      std::string holder;
      char text[64] = {};
      if (pread(lock_fd_, text, sizeof text - 1, 0) > 0 && std::strncmp(text, "pid ", 4) == 0)
        holder = " (pid " + std::string(text + 4, std::strcspn(text + 4, "\n")) + ")";
      std::cerr << "hexbench: another run" << holder << " is writing to " << path_ << "; waiting for it to finish\n";
      // Polled, so that a stop request (SIGINT, SIGTERM, SIGHUP) ends the wait within 50 ms,
      // whenever it arrives (a blocking flock would miss one that came just before it).
      while (flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
        const int reason = errno;
        if ((reason != EWOULDBLOCK && reason != EINTR) || (cancelled != nullptr && cancelled())) {
          close(lock_fd_);
          lock_fd_ = -1;
          if (reason == EWOULDBLOCK || reason == EINTR) throw StoppedWaiting("stopped while waiting for the run lock " + lock + holder);
          refuse(std::string("cannot take the run lock: ") + std::strerror(reason));
        }
        usleep(50000);
      }
    }
    // The name may have been removed (and made again) by the run that held it.
    struct stat named {};
    if (stat(lock.c_str(), &named) != 0 || named.st_ino != opened.st_ino || named.st_dev != opened.st_dev) {
      close(lock_fd_);
      lock_fd_ = -1;
      continue;
    }
    break;
  }
  char text[64] = {};
  const ssize_t length = pread(lock_fd_, text, sizeof text - 1, 0);
  const std::string held(text, length > 0 ? std::size_t(length) : 0);
  if (!held.empty() && (held.rfind("pid ", 0) != 0 || held.back() != '\n' ||
                        held.find_first_not_of("0123456789", 4) != held.size() - 1)) {
    close(lock_fd_);
    lock_fd_ = -1;
    throw ConfigError({{(fs::path(path_) / kLockName).string(), 0, 0, "", "",
                        "holds text hexbench did not write, so it is not hexbench's run lock; move it away"}});
  }
  const std::string mine = "pid " + std::to_string(getpid()) + "\n";
  if (ftruncate(lock_fd_, 0) != 0 || pwrite(lock_fd_, mine.data(), mine.size(), 0) != ssize_t(mine.size())) {
    // The pid is only for the message of a run that waits; the lock holds without it.
  }
}

OutputFolder::~OutputFolder() {
  if (lock_fd_ < 0) return;
  // A lock file this run made goes, while the lock is still held (a run waiting on it finds its
  // name gone and opens it again). The output folder stays: another run may be about to use it.
  if (created_lock_) {
    std::error_code error;
    fs::remove(fs::path(path_) / kLockName, error);
  }
  close(lock_fd_);  // releases the lock
}

void OutputFolder::checkNames(const std::vector<std::string>& names, const std::vector<std::string>& sources) const {
  checkResultNames(path_, names, sources);
}

void OutputFolder::checkIndex() const {
  const fs::path index = fs::path(path_) / "index.html";
  std::error_code error;
  const fs::file_status status = fs::symlink_status(index, error);
  if (!fs::exists(status)) return;
  bool ours = false;
  if (fs::is_regular_file(status)) {
    // The generator mark is in the first line of hexbench's index.
    std::ifstream in(index);
    std::string head(512, '\0');
    in.read(head.data(), std::streamsize(head.size()));
    head.resize(std::size_t(in.gcount()));
    ours = head.find(kIndexGenerator) != std::string::npos;
  }
  if (!ours)
    throw ConfigError({{index.string(), 0, 0, "", "",
                        "refusing to replace it: hexbench did not write it (its run index carries " + std::string(kIndexGenerator) +
                            "); move it away or choose another --out"}});
}

void OutputFolder::writeIndex(const std::string& html) const {
  checkIndex();
  writeFileAtomically((fs::path(path_) / "index.html").string(), html);
}

std::vector<std::string> OutputFolder::resultFolders() const {
  std::vector<std::string> names;
  std::error_code error;
  for (auto it = fs::directory_iterator(path_, error); !error && it != fs::directory_iterator(); it.increment(error)) {
    const std::string name = it->path().filename().string();
    std::string scenario;
    if (!isReservedScenarioName(name) && fs::is_directory(it->symlink_status(error)) && readMarker(it->path() / kResultMarker, scenario) &&
        scenario == name)
      names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

void checkOutputFolderPlace(const std::string& out) { refuseInsideResultFolder(out); }

void checkScenarioNames(const std::vector<std::string>& names, const std::vector<std::string>& sources) {
  std::vector<ConfigProblem> problems;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (isReservedScenarioName(names[i]) && !isReservedResultName(names[i]))
      problems.push_back({sources[i], 0, 0, "", "",
                          "its name " + names[i] + " is one hexbench gives the folders of a study's shards and Slurm scripts "
                          "(NAME.shard-K-of-N, NAME.slurm, NAME.shards), which its results would replace; rename the file"});
  if (!problems.empty()) throw ConfigError(problems);
}

void checkResultNames(const std::string& out, const std::vector<std::string>& names, const std::vector<std::string>& sources) {
  std::vector<ConfigProblem> problems;
  std::map<std::string, std::string> first;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& name = names[i];
    const fs::path target = fs::path(out) / name;
    if (isReservedResultName(name)) {
      problems.push_back({sources[i], 0, 0, "", "",
                          "its results would go to " + target.string() +
                              ", a name hexbench reserves (golden, index.html, or a name starting with '.'); rename the file"});
      continue;
    }
    // The staging folder's name is the longest: the prefix, the name, a dot and 16 hex digits;
    // a file inside gets up to kResultFileNameRoom bytes.
    const std::size_t staging_name = std::strlen(kStagingPrefix) + name.size() + 17;
    if (staging_name > NAME_MAX || out.size() + 1 + staging_name + 1 + kResultFileNameRoom >= PATH_MAX) {
      problems.push_back({sources[i], 0, 0, "", "",
                          "its result folder name (" + std::to_string(name.size()) + " bytes) is too long for " +
                              target.parent_path().string() + ": names up to " +
                              std::to_string(NAME_MAX - std::strlen(kStagingPrefix) - 17) +
                              " bytes, and the output path with a file in it under " + std::to_string(PATH_MAX) +
                              "; shorten the file name or the --out path"});
      continue;
    }
    const auto [it, fresh] = first.emplace(name, sources[i]);
    if (!fresh) {
      problems.push_back({sources[i], 0, 0, "", "",
                          "writes the same result folder " + target.string() + " as " + it->second +
                              "; run them into different --out folders or rename one"});
      continue;
    }
    std::error_code error;
    std::string foreign;
    if (!fs::exists(fs::symlink_status(target, error))) continue;
    if (!writtenByHexbench(target, name, &foreign))
      problems.push_back({sources[i], 0, 0, "", "",
                          "refusing to replace " + target.string() + ": hexbench did not write it (no " +
                              kResultMarker + " of hexbench's for this scenario in it); move it away or choose another --out"});
    else if (!foreign.empty())
      problems.push_back({sources[i], 0, 0, "", "",
                          "refusing to replace " + target.string() + ": it holds " + foreign +
                              ", which hexbench did not write; move that away or choose another --out"});
  }
  if (!problems.empty()) throw ConfigError(problems);
}

std::vector<std::string> OutputFolder::write(const ResultFiles& files, bool (*cancelled)(),
                                             std::shared_ptr<const ScenarioPage>* page) const {
  std::vector<std::string> notes;
  const fs::path out(path_);
  const fs::path final_dir = out / files.scenario;
  const fs::path staging = out / (kStagingPrefix + files.scenario + "." + randomSuffix());
  fs::create_directories(staging);
  try {
    // The marker first, with every file the folder will hold: what is not listed is not ours.
    std::string marker = kMarkerHeader + files.scenario + "\n";
    for (const std::string& name : resultFileNames(*files.results)) marker += name + "\n";
    writeFileAtomically((staging / kResultMarker).string(), marker);
    for (const TextFile& f : files.results->files) writeFileAtomically((staging / f.name).string(), f.text);
    for (const ResultTable& t : files.results->tables)
      writeFileAtomically((staging / (t.name + ".csv")).string(), [&](const TextSink& sink) { writeCsv(t, sink); });
    writeFileAtomically((staging / "record.json").string(), files.record_json);
    if (!gnuplotAvailable() && !files.results->plots.empty())
      notes.push_back(std::to_string(files.results->plots.size()) +
                      " plot(s) not drawn: gnuplot is not installed (the tables are complete)");
    std::vector<std::string> drawn;
    if (gnuplotAvailable()) {
      for (const Plot& p : files.results->plots) {
        // gnuplot instances started at the same moment can trip over each other (font cache);
        // a second attempt nearly always succeeds. A plot that still fails fails the scenario
        // (its folder is not put in place); one with nothing to draw is only noted.
        PlotOutcome plot = renderPlot(p, staging.string(), files.plot_heading);
        for (int attempt = 1; attempt < 3 && plot.status == PlotOutcome::Status::kFailed; ++attempt)
          plot = renderPlot(p, staging.string(), files.plot_heading);
        if (plot.status == PlotOutcome::Status::kFailed) throw std::runtime_error(plot.message);
        if (plot.status == PlotOutcome::Status::kNoData) notes.push_back(plot.message);
        else drawn.push_back(p.name);
      }
    }
    // The report after the plots: it links those that were drawn.
    auto made = std::make_shared<const ScenarioPage>(
        scenarioPage(files.scenario, files.kind, files.hexapod, files.description, *files.results, drawn));
    writeFileAtomically((staging / "report.md").string(), toMarkdown(*made));
    syncFolder(staging);
    if (cancelled != nullptr && cancelled()) {
      std::error_code ignored;
      removeResultFolder(staging, ignored);
      return notes;
    }
    // The old folder is checked again, just before it goes: something put into it while this
    // scenario ran is the user's.
    const bool exists = fs::exists(fs::symlink_status(final_dir));
    std::string foreign;
    if (exists && (!writtenByHexbench(final_dir, files.scenario, &foreign) || !foreign.empty()))
      throw ConfigError({{final_dir.string(), 0, 0, "", "", "not replaced: " +
                              (foreign.empty() ? std::string("it is no longer a result folder of hexbench's")
                                               : "it now holds " + foreign + ", which hexbench did not write") +
                              "; the new results were not kept"}});
    // One atomic step: exchange with the old folder when there is one, else a rename that
    // refuses to replace anything that appeared meanwhile.
    if (renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, final_dir.c_str(), exists ? RENAME_EXCHANGE : RENAME_NOREPLACE) != 0)
      throw std::runtime_error("cannot put " + final_dir.string() + " in place: " + std::strerror(errno));
    syncFolder(out);
    if (page != nullptr) *page = std::move(made);
  } catch (...) {
    std::error_code ignored;
    removeResultFolder(staging, ignored);
    throw;
  }
  // The new folder is in place; the old one, now under the staging name, goes. If it cannot
  // (a folder the user made read-only), the results still stand and the run says what is left.
  std::error_code error;
  if (fs::exists(fs::symlink_status(staging, error)) && !removeResultFolder(staging, error))
    notes.push_back("the old folder could not be removed (" + error.message() + "); it is left as " +
                            staging.string());
  return notes;
}

}  // namespace hexbench::sim
