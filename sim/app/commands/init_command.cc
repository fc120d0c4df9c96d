// hexbench init NAME [--joints|--symmetric]: a new folder NAME with a commented hexapod file whose
// every value is marked as an assumption, and one scenario per kind that uses it.
//
// Tests: tests/sim/app/init_test.cc.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <system_error>

#include "common/files.h"
#include "common/text.h"
#include "sim/app/commands/command.h"
#include "sim/app/exit_codes.h"
#include "sim/app/hexapod_template.h"

namespace hexbench::sim::commands {
namespace {

namespace fs = std::filesystem;

class InitCommand : public Command {
 public:
  CLI::App* define(CLI::App& program) override {
    CLI::App* c = program.add_subcommand("init", "Write a new folder with a commented hexapod file and one scenario per kind");
    c->add_option("name", name_, "the folder to create (it must not exist); its hexapod is hexapod.yaml in it")->required();
    CLI::Option* joints = c->add_flag("--joints", joints_, "give the geometry as the twelve hinge centres");
    CLI::Option* symmetric = c->add_flag("--symmetric", symmetric_, "give the geometry as the symmetric 6-6 layout (the default)");
    joints->excludes(symmetric);
    return c;
  }

  int run(const Invocation&) override {
    std::string given = name_;
    while (given.size() > 1 && given.back() == '/') given.pop_back();  // "my_m2/" is the folder my_m2
    const fs::path folder = fs::path(given).lexically_normal();
    const std::string stem = folder.filename().string();
    const auto refuse = [&](const std::string& why) {
      std::cerr << "hexbench init: " << terminalEscaped(name_) << ": " << why << "\n";
      return kExitBadInput;
    };
    // The folder's name goes into the files' comments: letters, digits and . _ - only.
    if (stem.empty() || stem == "." || stem == ".." ||
        !std::all_of(stem.begin(), stem.end(), [](unsigned char ch) { return std::isalnum(ch) || ch == '.' || ch == '_' || ch == '-'; }))
      return refuse("a new folder's name, of letters, digits and . _ - (the path before it may be anything)");
    std::error_code error;
    if (fs::exists(fs::symlink_status(folder, error))) return refuse("already exists: init writes a new folder and never replaces one");
    const fs::path parent = folder.parent_path().empty() ? fs::path(".") : folder.parent_path();
    if (!fs::is_directory(parent, error)) return refuse("its parent folder " + parent.string() + " does not exist (init creates one folder)");
    const std::vector<TemplateFile> files = templateFiles(stem, joints_, std::string(HEXBENCH_SOURCE_DIR) + "/scenarios");
    // Written in a staging folder beside it and renamed whole: a new folder complete, or none.
    const fs::path staging = parent / ("." + stem + ".init-" + std::to_string(::getpid()));
    if (!fs::create_directory(staging, error)) return refuse("cannot write in " + parent.string() + ": " + error.message());
    try {
      for (const TemplateFile& f : files) writeFileAtomically((staging / f.name).string(), f.text);
      // Never over a folder that appeared meanwhile (a plain rename would replace an empty one).
      if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, folder.c_str(), RENAME_NOREPLACE) != 0)
        throw std::runtime_error(std::string("cannot create it: ") + std::strerror(errno));
    } catch (const std::exception& e) {
      fs::remove_all(staging, error);
      return refuse(e.what());
    }
    std::cout << "wrote " << folder.string() << "/: hexapod.yaml (" << (joints_ ? "joints" : "symmetric")
              << " form; every value a template value marked as an assumption) and " << files.size() - 1
              << " scenarios and pose files\nnext: edit " << (folder / "hexapod.yaml").string()
              << ", then `hexbench check " << folder.string() << "` and `hexbench run " << folder.string()
              << " --out results-" << stem << "`\n";
    return kExitOk;
  }

 private:
  std::string name_;
  bool joints_ = false, symmetric_ = false;
};

}  // namespace

std::unique_ptr<Command> makeInitCommand() { return std::make_unique<InitCommand>(); }

}  // namespace hexbench::sim::commands
