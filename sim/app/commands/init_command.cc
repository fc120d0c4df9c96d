// hexbench init NAME [--joints|--symmetric]: a new folder NAME with a commented hexapod file whose
// every value is marked as an assumption, and one scenario per kind that uses it.
//
// Tests: tests/sim/app/init_test.cc.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <system_error>

#include "common/config_error.h"
#include "common/files.h"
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
    const fs::path folder = fs::path(name_).lexically_normal();
    std::error_code error;
    if (fs::exists(fs::symlink_status(folder, error)))
      throw ConfigError({{"", 0, 0, "name", name_, "already exists: init writes a new folder and never replaces one"}});
    const std::string stem = folder.filename().string();
    if (stem.empty() || stem == "." || stem == "..")
      throw ConfigError({{"", 0, 0, "name", name_, "names no folder to create"}});
    const std::vector<TemplateFile> files = templateFiles(stem, joints_, std::string(HEXBENCH_SOURCE_DIR) + "/scenarios");
    // Written in a staging folder beside it and renamed whole: a new folder complete, or none.
    const fs::path staging = folder.parent_path() / ("." + stem + ".init-" + std::to_string(::getpid()));
    fs::create_directories(staging);
    try {
      for (const TemplateFile& f : files) writeFileAtomically((staging / f.name).string(), f.text);
      // Never over a folder that appeared meanwhile (a plain rename would replace an empty one).
      if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, folder.c_str(), RENAME_NOREPLACE) != 0)
        throw ConfigError({{"", 0, 0, "name", name_, std::string("cannot create it: ") + std::strerror(errno)}});
    } catch (...) {
      fs::remove_all(staging, error);
      throw;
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
