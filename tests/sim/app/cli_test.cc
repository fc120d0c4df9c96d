// Runs the `hexbench` program as a user would.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/sim/app/run_command.h"

namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using hexbench::testing::CommandRun;

CommandRun hexbench(const std::string& arguments) { return hexbench::testing::runHexbench(arguments, HEXBENCH_SOURCE_DIR); }

TEST(Cli, HelpOnEveryCommand) {
  for (const char* command : {"--help", "ik --help", "fk --help"}) {
    const CommandRun run = hexbench(command);
    EXPECT_EQ(run.exit_code, 0) << command;
    EXPECT_THAT(run.output, HasSubstr("Usage:")) << command;
  }
  EXPECT_THAT(hexbench("ik --help").output, HasSubstr("--gamma-deg"));
  EXPECT_THAT(hexbench("fk --help").output, HasSubstr("--lengths-mm"));
}

TEST(Cli, InverseKinematicsOfTheDefaultHexapod) {
  const CommandRun run = hexbench("ik --gamma-deg 0.6");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("hexapod: " HEXBENCH_SOURCE_DIR "/scenarios/hexapod.yaml"));
  EXPECT_THAT(run.output, HasSubstr("passive_length_um"));
  // Every leg's status is ok: a leg outside a limit would say "limit: leg …" (next test).
  EXPECT_THAT(run.output, Not(HasSubstr("limit:")));
}

TEST(Cli, InverseKinematicsCsvHasUnitsInTheHeader) {
  const CommandRun run = hexbench("ik --x-mm 6 --format csv");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.output.rfind("pose,leg,length_mm,delta_length_um,active_length_um,passive_length_um,twist_deg,", 0), 0u)
      << run.output;
}

TEST(Cli, InverseKinematicsInMicrometresArcsecondsMotorAnglesAndCounts) {
  // um and arcsec are the same pose as mm and deg, and the leg table can say um and the motor.
  EXPECT_EQ(hexbench("ik --x-um 6000 --gamma-arcsec 2160 --format csv").output,
            hexbench("ik --x-mm 6 --gamma-deg 0.6 --format csv").output);
  const CommandRun fine = hexbench("ik --z-um 1 --length-unit um --motor --format csv");
  ASSERT_EQ(fine.exit_code, 0) << fine.output;
  EXPECT_THAT(fine.output, HasSubstr("pose,leg,length_um,"));
  EXPECT_THAT(fine.output, HasSubstr(",motor_angle_deg,encoder_counts,status"));
  // 1 um of piston: each leg about 0.84 um longer; a 1 mm lead and a 100:1 drive turn the motor
  // by -0.84e-3 turns x 100 x 360 deg = -30 deg (the motor turns against the nut's advance),
  // 837 counts of a 10000-count encoder.
  EXPECT_THAT(fine.output, HasSubstr(",0.83679363283,0.83679363283,"));
  EXPECT_THAT(fine.output, HasSubstr(",-30.1245707819,-837,ok"));
  EXPECT_EQ(hexbench("fk --delta-um 1000,1000,1000,1000,1000,1000 --format csv").output,
            hexbench("fk --delta-mm 1,1,1,1,1,1 --format csv").output);
  const CommandRun both = hexbench("ik --x-um 1 --x-mm 1");
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_THAT(both.output, HasSubstr("--x-mm excludes --x-um"));
}

TEST(Cli, InverseKinematicsCompensatedForTheStructure) {
  const CommandRun run = hexbench("ik --x-mm 3 --beta-deg 0.3 --compensate --elevation-deg 30");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("compensated for the compliant model at elevation 30 deg, payload on"));
  EXPECT_THAT(run.output, HasSubstr("leg  rigid_active_um  compensated_active_um  correction_um"));
  // The rigid command misses by the sag and decentre under the tilted gravity (79 um in x); the
  // compensated one reaches the pose to the nanometre.
  EXPECT_THAT(run.output, HasSubstr("reached minus desired, rigid command      : x -78.96"));
  EXPECT_THAT(run.output, ::testing::MatchesRegex("(.|\n)*compensated command: x -?[0-9.]+e-0[7-9] um(.|\n)*"));
  // As CSV, one table: the legs with the conditions and both reached poses on each row.
  const CommandRun csv = hexbench("ik --z-mm 1 --compensate --payload off --format csv");
  ASSERT_EQ(csv.exit_code, 0) << csv.output;
  EXPECT_EQ(csv.output.rfind("leg,rigid_active_um,compensated_active_um,correction_um,rigid_motor_deg,"
                             "compensated_motor_deg,rigid_counts,compensated_counts,elevation_deg,payload,temperature_K,"
                             "rigid_error_x_um,",
                             0),
            0u);
  EXPECT_EQ(std::count(csv.output.begin(), csv.output.end(), '\n'), 7);  // a header and six legs
  // Warm legs lift the platform, and the compensation shortens them by about 7.2 um/K (the
  // default thermal expansion, mapped through the legs' tilt); 70 K is 0.5 mm, more than half a
  // lead, which used to land on an equilibrium a whole screw turn away.
  const CommandRun warm = hexbench("ik --compensate --payload off --temperature-K 70");
  ASSERT_EQ(warm.exit_code, 0) << warm.output;
  EXPECT_THAT(warm.output, HasSubstr("reached minus desired, rigid command      : x "));
  EXPECT_THAT(warm.output, ::testing::MatchesRegex("(.|\n)*rigid command      : x [^,]*, y [^,]*, z 6[0-9][0-9]\\.[0-9]+ um(.|\n)*"));
  EXPECT_THAT(warm.output, ::testing::MatchesRegex("(.|\n)*\n  1 +-?[0-9.]+ +-?[0-9.]+ +-50[0-9]\\.[0-9]+ (.|\n)*"));
  // A compensated command beyond the stroke is not handed out.
  const CommandRun far = hexbench("ik --x-mm 19.4 --compensate --elevation-deg 0");
  EXPECT_EQ(far.exit_code, 2);
  EXPECT_THAT(far.output, HasSubstr("the compensated command is outside the hexapod's limits"));
  const CommandRun hot = hexbench("ik --compensate --temperature-K 101");
  EXPECT_EQ(hot.exit_code, 2);
  EXPECT_THAT(hot.output, HasSubstr("'101' K is outside [-100, 100] K"));
  const CommandRun alone = hexbench("ik --elevation-deg 30");
  EXPECT_EQ(alone.exit_code, 2);
  EXPECT_THAT(alone.output, HasSubstr("--elevation-deg requires --compensate"));
}

TEST(Cli, PoseOutsideTheLimitsExitsWithTwoAndNamesTheLimit) {
  const CommandRun run = hexbench("ik --z-mm 13");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("the pose is outside the hexapod's limits"));
  EXPECT_THAT(run.output, HasSubstr("leg 1: stroke 10.9168 mm is outside [-10, 10] mm"));
  EXPECT_THAT(run.output, HasSubstr("limit: leg 1: stroke"));
}

TEST(Cli, ForwardKinematicsRoundTrip) {
  const CommandRun run = hexbench("fk --delta-mm 1,1,1,1,1,1");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  // 1 mm on every leg is a pure piston of about 1 mm / cos(33.2°) = 1.195 mm.
  EXPECT_THAT(run.output, HasSubstr("542.494643524"));
  EXPECT_THAT(run.output, HasSubstr("1194.643524"));
  EXPECT_THAT(run.output, HasSubstr("iterations"));
}

TEST(Cli, ForwardKinematicsWithoutSolutionIsAnErrorNotAPose) {
  const CommandRun run = hexbench("fk --lengths-mm 100,2000,100,2000,100,2000");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr("found no pose for these leg lengths"));
  EXPECT_THAT(run.output, Not(HasSubstr("pose X_BP")));
}

// The default hexapod is the source tree's, never a scenarios/hexapod.yaml of the working folder
// (a temporary folder or the build tree): one planted there changed ik's answer silently.
TEST(Cli, IkAndFkNeverTakeAHexapodFromTheWorkingFolder) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("hexbench_cli_cwd_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir / "scenarios");
  std::ofstream(dir / "scenarios" / "hexapod.yaml") << "schema_version: 1\n";  // not a hexapod at all
  for (const char* command : {"ik --x-mm 1", "fk --delta-mm 1,1,1,1,1,1"}) {
    const CommandRun run = hexbench::testing::runHexbench(command, dir.string());
    EXPECT_EQ(run.exit_code, 0) << command << run.output;
    EXPECT_THAT(run.output, HasSubstr("hexapod: " HEXBENCH_SOURCE_DIR "/scenarios/hexapod.yaml")) << command;
  }
  std::filesystem::remove_all(dir);
}

// Out of iterations, fk did not converge (4); lengths no pose has stay bad input (2, below).
TEST(Cli, ForwardKinematicsOutOfIterationsExitsWithFour) {
  const CommandRun run = hexbench("fk --delta-mm 9,-9,9,-9,9,-9 --max-iterations 1");
  EXPECT_EQ(run.exit_code, 4) << run.output;
  EXPECT_THAT(run.output, HasSubstr("more --max-iterations may find one"));
}

// An output folder inside a result folder would be deleted by the next run of that scenario
// (and made the folder look foreign, a false reason); an output folder that cannot be written is
// bad input, before anything is tried.
TEST(Cli, AnOutputFolderInsideAResultFolderOrUnwritableIsRefused) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("hexbench_cli_out_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string scenario = HEXBENCH_SOURCE_DIR "/scenarios/stiffness.yaml";
  ASSERT_EQ(hexbench::testing::runHexbench({"run", scenario, "--out", (dir / "res").string()}).exit_code, 0);
  for (const std::string command : {"run", "check"}) {
    for (const std::filesystem::path& out : {dir / "res" / "stiffness", dir / "res" / "stiffness" / "deeper" / "x"}) {
      const CommandRun run = hexbench::testing::runHexbench({command, scenario, "--out", out.string()});
      EXPECT_EQ(run.exit_code, 2) << command << " " << out << run.output;
      EXPECT_THAT(run.output, HasSubstr("lies inside " + (dir / "res" / "stiffness").string() +
                                        ", a folder hexbench writes and replaces as a whole"));
    }
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "res" / "stiffness" / "deeper"));
  // Also when the result folder lost its marker (its record.json says whose it is).
  std::filesystem::remove(dir / "res" / "stiffness" / ".hexbench-result");
  const CommandRun markerless = hexbench::testing::runHexbench({"run", scenario, "--out", (dir / "res" / "stiffness" / "sub").string()});
  EXPECT_EQ(markerless.exit_code, 2) << markerless.output;
  EXPECT_THAT(markerless.output, HasSubstr("a folder hexbench writes and replaces as a whole"));
  // Read-only: a read-only tmpfs as root (who may write anything else), a folder of mode 555 otherwise.
  const std::filesystem::path ro = dir / "ro";
  std::filesystem::create_directories(ro);
  const bool mounted = geteuid() == 0 && mount("tmpfs", ro.c_str(), "tmpfs", MS_RDONLY, "size=1m") == 0;
  if (!mounted) std::filesystem::permissions(ro, std::filesystem::perms(0555));
  if (mounted || geteuid() != 0) {
    const CommandRun run = hexbench::testing::runHexbench({"run", scenario, "--out", ro.string()});
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_THAT(run.output, HasSubstr(ro.string() + ": --out = " + ro.string() + ": cannot be written ("));
  }
  if (mounted) umount2(ro.c_str(), MNT_DETACH);
  std::filesystem::permissions(ro, std::filesystem::perms(0755));
  std::filesystem::remove_all(dir);
}

TEST(Cli, BadArgumentsExitWithTwo) {
  struct Case {
    const char* arguments;
    const char* message;
  };
  for (const Case& c : {Case{"", "A subcommand is required"},
                        Case{"ik --x-mm nan", "--x-mm: 'nan' is not a finite number"},
                        Case{"ik --x-mm six", "--x-mm: 'six' is not a finite number"},
                        Case{"ik --speed 3", "The following arguments were not expected: 3 --speed"},
                        Case{"ik --format xml", "--format: xml not in {table,csv}"},
                        Case{"ik --x-mm 1e200", "--x-mm: '1e200' is beyond +-100000 mm (100 m)"},
                        Case{"ik --gamma-deg -200", "--gamma-deg: '-200' is beyond +-180 deg"},
                        Case{"ik --hexapod /nonexistent.yaml", "File does not exist: /nonexistent.yaml"},
                        Case{"fk", "--lengths-mm, --delta-mm or --delta-um is required"},
                        Case{"fk --delta-mm 1,2,3", "--delta-mm: At least 6 required but received 3"},
                        Case{"fk --delta-mm 1,1,1,1,1,1 --lengths-mm 1,1,1,1,1,1", "excludes"},
                        Case{"frobnicate", "unknown command 'frobnicate' (commands: ik, fk, run, merge, slurm, check, list, compare, init)"},
                        Case{"--bogus", "unknown option '--bogus' (options follow a command: ik, fk, run"},
                        Case{"run scenarios --jobs abc", "--jobs: 'abc' is not a whole number"},
                        Case{"run scenarios --jobs 0", "--jobs: Value 0 not in range 1 to 256"}}) {
    const CommandRun run = hexbench(c.arguments);
    EXPECT_EQ(run.exit_code, 2) << c.arguments << "\n" << run.output;
    EXPECT_THAT(run.output, HasSubstr(c.message)) << c.arguments;
    EXPECT_THAT(run.output, HasSubstr("Run with --help for usage.")) << c.arguments;
  }
}

TEST(Cli, ForwardKinematicsBeyondTheStrokeIsALimitNotAnAnswer) {
  // At the end of the stroke, exactly: inside (the pose computed from the lengths comes back a
  // rounding error beyond it, which used to read "stroke 10 mm is outside [-10, 10] mm").
  for (const char* at_end : {"fk --delta-mm 10,0,0,0,0,0", "fk --delta-mm -10,0,0,0,0,0"}) {
    const CommandRun end = hexbench(at_end);
    EXPECT_EQ(end.exit_code, 0) << at_end << "\n" << end.output;
  }
  const CommandRun run = hexbench("fk --delta-mm 20,20,20,20,20,20");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_THAT(run.output, HasSubstr("the leg lengths are outside the hexapod's limits"));
  EXPECT_THAT(run.output, HasSubstr("limit: leg 1: stroke 20 mm is outside [-10, 10] mm"));
}

TEST(Cli, OnlyRegularFilesAreReadAndAnEmptyFolderIsAnError) {
  const std::string dir = "/tmp/hexbench_cli_files_" + std::to_string(getpid());
  std::filesystem::create_directories(dir + "/empty");
  std::filesystem::create_directories(dir + "/folder.yaml");
  ASSERT_EQ(mkfifo((dir + "/pipe.yaml").c_str(), 0600), 0);
  // A FIFO would block a reader for ever; it is refused at once.
  const CommandRun fifo = hexbench("check " + dir + "/pipe.yaml");
  EXPECT_EQ(fifo.exit_code, 2);
  EXPECT_THAT(fifo.output, HasSubstr(dir + "/pipe.yaml: is not a regular file (a FIFO, socket or device)"));
  const CommandRun folder = hexbench("run " + dir + "/empty --out " + dir + "/out");
  EXPECT_EQ(folder.exit_code, 2);
  EXPECT_THAT(folder.output, HasSubstr(dir + "/empty: holds no scenario file"));
  // Larger than 16 MiB: refused without reading it.
  {
    std::ofstream big(dir + "/big.yaml");
    big << "schema_version: 1\n# " << std::string(17u << 20, 'x') << "\n";
  }
  const CommandRun huge = hexbench("check " + dir + "/big.yaml");
  EXPECT_EQ(huge.exit_code, 2);
  EXPECT_THAT(huge.output, HasSubstr("larger than the 16 MiB a configuration file may have"));
  std::filesystem::remove_all(dir);
}

TEST(Cli, BadHexapodFileExitsWithTwoAndNamesThePlace) {
  char path[] = "/tmp/hexbench_cli_test_XXXXXX";
  const int fd = mkstemp(path);
  ASSERT_GE(fd, 0);
  const std::string text = "schema_version: 1\ngeometry: 3\n";
  ASSERT_EQ(write(fd, text.data(), text.size()), static_cast<ssize_t>(text.size()));
  close(fd);
  const CommandRun run = hexbench(std::string("ik --hexapod ") + path);
  std::remove(path);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr(std::string(path) + ":2:1: geometry = 3: expected a map of keys, found \"3\""));
  EXPECT_THAT(run.output, HasSubstr(std::string(path) + ":1:1: actuator: missing required section"));
}

}  // namespace
