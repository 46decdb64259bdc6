// The Debian package as an integrator receives it: what dpkg says of it, where its files land,
// what installing it does to a system (a throw-away root, never this machine), and lintian.
#include "tests/support/program_run.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using handgrid::test::ProgramRun;
using handgrid::test::run_program;

// Made by the Package.Build fixture (tests/packaging/CMakeLists.txt).
fs::path package() {
  return fs::path(HANDGRID_TEST_PACKAGE_DIR) /
         ("handgrid_" + std::string(HANDGRID_VERSION) + "_" + HANDGRID_DEB_ARCH + ".deb");
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(DebPackage, ControlFieldsNameTheArchitectureAndRuntimeDependencies) {
  ASSERT_TRUE(fs::exists(package())) << package();
  const ProgramRun fields = run_program("dpkg-deb --field '" + package().string() + "'");
  ASSERT_EQ(fields.exit_code, 0) << fields.output;
  EXPECT_NE(fields.output.find("Package: handgrid\n"), std::string::npos) << fields.output;
  EXPECT_NE(fields.output.find("Architecture: " + std::string(HANDGRID_DEB_ARCH) + "\n"),
            std::string::npos)
      << fields.output;
  EXPECT_NE(fields.output.find("libopencv-core406"), std::string::npos) << fields.output;
  EXPECT_NE(fields.output.find("libyaml-cpp0.7"), std::string::npos) << fields.output;
}

TEST(DebPackage, ShipsProgramsConfigurationUnitAndData) {
  const ProgramRun contents = run_program("dpkg-deb --contents '" + package().string() + "'");
  ASSERT_EQ(contents.exit_code, 0) << contents.output;
  for (const char* path :
       {"./usr/bin/handgridd", "./usr/bin/handgrid", "./etc/handgrid/handgrid.yaml",
        "./lib/systemd/system/handgridd.service", "./lib/udev/rules.d/60-handgrid.rules",
        "./lib/systemd/network/80-handgrid-can.network",
        "./usr/share/handgrid/board/raspberry-pi-4.yaml",
        "./usr/share/handgrid/tower-task.model.yaml",
        "./usr/share/handgrid/tower-task.grammar.yaml",
        "./usr/share/handgrid/recordings/sim-default/recording.yaml",
        "./usr/share/doc/handgrid/copyright", "./usr/share/doc/handgrid/changelog.gz"}) {
    EXPECT_NE(contents.output.find(std::string(path) + "\n"), std::string::npos) << path;
  }
  EXPECT_EQ(contents.output.find("./usr/etc/"), std::string::npos) << "configuration under /usr";
}

TEST(DebPackage, ConfigurationIsAConffile) {
  const fs::path dir = fs::path(::testing::TempDir()) / "deb_control";
  fs::remove_all(dir);
  const ProgramRun control =
      run_program("dpkg-deb --control '" + package().string() + "' '" + dir.string() + "'");
  ASSERT_EQ(control.exit_code, 0) << control.output;
  EXPECT_EQ(read_file(dir / "conffiles"), "/etc/handgrid/handgrid.yaml\n");
  EXPECT_TRUE(fs::exists(dir / "postinst"));
}

// The ELF header's e_machine (bytes 18-19, little-endian) of each packaged program: 183 is
// EM_AARCH64, 62 EM_X86_64. A cross build that packed host programs, or the reverse, fails here.
TEST(DebPackage, ProgramsAreBuiltForThePackageArchitecture) {
  const int expected_machine = std::string(HANDGRID_DEB_ARCH) == "arm64" ? 183 : 62;
  const fs::path dir = fs::path(::testing::TempDir()) / "deb_files";
  fs::remove_all(dir);
  const ProgramRun unpack =
      run_program("dpkg-deb -x '" + package().string() + "' '" + dir.string() + "'");
  ASSERT_EQ(unpack.exit_code, 0) << unpack.output;
  for (const char* program : {"usr/bin/handgridd", "usr/bin/handgrid"}) {
    const std::string bytes = read_file(dir / program);
    ASSERT_GT(bytes.size(), 20u) << program;
    EXPECT_EQ(bytes[0], '\x7f') << program;
    EXPECT_EQ(bytes.substr(1, 3), "ELF") << program;
    const int machine =
        static_cast<unsigned char>(bytes[18]) | (static_cast<unsigned char>(bytes[19]) << 8);
    EXPECT_EQ(machine, expected_machine)
        << program << " in the " << HANDGRID_DEB_ARCH << " package";
  }
}

#if HANDGRID_NATIVE_BUILD
// dpkg installs into an empty root with its own database; the maintainer scripts run outside a
// chroot with DPKG_ROOT set, so postinst must create the user in that root and nowhere else.
TEST(DebPackage, InstallsIntoAThrowAwayRootAndCreatesTheServiceUser) {
  const fs::path root = fs::path(::testing::TempDir()) / "deb_root";
  fs::remove_all(root);
  for (const char* d :
       {"var/lib/dpkg/info", "var/lib/dpkg/updates", "var/lib/dpkg/triggers", "etc"}) {
    fs::create_directories(root / d);
  }
  std::ofstream(root / "var/lib/dpkg/status") << "";
  std::ofstream(root / "etc/passwd") << "root:x:0:0:root:/root:/bin/sh\n";
  std::ofstream(root / "etc/group") << "root:x:0:\nvideo:x:44:\ndialout:x:20:\n";
  std::ofstream(root / "etc/shadow") << "root:*:19000:0:99999:7:::\n";
  std::ofstream(root / "etc/gshadow") << "root:*::\nvideo:*::\ndialout:*::\n";
  const std::string before_host_passwd = read_file("/etc/passwd");

  // A non-root tester (a CI user) installs as root of its own user namespace, which may write
  // the files it owns, as the real install's root may write /etc.
  const std::string as_root = ::geteuid() == 0 ? "" : "unshare --map-root-user ";
  const ProgramRun install =
      run_program(as_root + "dpkg --root='" + root.string() +
                  "' --force-script-chrootless --force-depends --force-not-root "
                  "--log=/dev/null --install '" +
                  package().string() + "'");
  ASSERT_EQ(install.exit_code, 0) << install.output;

  for (const char* path :
       {"usr/bin/handgridd", "etc/handgrid/handgrid.yaml", "lib/systemd/system/handgridd.service",
        "usr/share/handgrid/recordings/sim-default/recording.yaml"}) {
    EXPECT_TRUE(fs::exists(root / path)) << path;
  }
  const ProgramRun status = run_program("dpkg --root='" + root.string() + "' --status handgrid");
  EXPECT_NE(status.output.find("Status: install ok installed"), std::string::npos) << status.output;

  const std::string passwd = read_file(root / "etc/passwd");
  EXPECT_NE(passwd.find("\nhandgrid:"), std::string::npos) << passwd;
  const std::string group = read_file(root / "etc/group");
  EXPECT_NE(group.find("video:x:44:handgrid"), std::string::npos) << group;
  EXPECT_NE(group.find("dialout:x:20:handgrid"), std::string::npos) << group;
  EXPECT_EQ(read_file("/etc/passwd"), before_host_passwd) << "postinst touched the host";

  // The installed daemon validates its installed configuration (the /usr prefix maps to /etc
  // only when installed at /usr, so here it reads the root's copy given explicitly).
  const ProgramRun check =
      run_program("'" + (root / "usr/bin/handgridd").string() + "' --check-config --config '" +
                  (root / "etc/handgrid/handgrid.yaml").string() + "'");
  EXPECT_EQ(check.exit_code, 0) << check.output;
}
#endif

TEST(DebPackage, LintianReportsNoErrors) {
  const ProgramRun lintian =
      run_program("lintian --no-tag-display-limit '" + package().string() + "'");
  std::istringstream lines(lintian.output);
  std::string line, errors;
  while (std::getline(lines, line)) {
    if (line.rfind("E: ", 0) == 0) errors += line + "\n";
  }
  EXPECT_EQ(errors, "");
  EXPECT_NE(lintian.exit_code, -1) << lintian.output;
}

}  // namespace
