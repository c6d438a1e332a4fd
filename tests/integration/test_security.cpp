// DDS Security with real processes: the material from launch_scripts/make_certs.sh, the config
// config/dds/secure.xml; intruders without the CA, without permission, or without security; a
// section whose older material lacks the SectionSummary topic.  DDS domains 36, 37.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "process.hpp"

namespace fs = std::filesystem;
using namespace windloads;
using test_support::kBin;
using test_support::kConfig;
using test_support::Process;

namespace {
std::vector<std::string> as(const std::string& certs, const std::string& role, const std::string& config,
                            std::vector<std::string> command) {
    std::vector<std::string> argv{"/usr/bin/env", "WINDLOADS_CERTS=" + certs, "WINDLOADS_ROLE=" + role,
                                  "CYCLONEDDS_URI=file://" + config};
    argv.insert(argv.end(), command.begin(), command.end());
    return argv;
}
}  // namespace

TEST(Security, OnlyAuthenticatedAndPermittedParticipantsChangeLoads) {
    const fs::path dir = fs::temp_directory_path() / ("windloads_sec_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string script = std::string(WINDLOADS_SOURCE_DIR) + "/launch_scripts/make_certs.sh";
    ASSERT_TRUE(Process::exited_with(Process({"/bin/bash", script, (dir / "ours").string()}, (dir / "ours.log").string()).wait(120), 0));
    ASSERT_TRUE(Process::exited_with(
        Process({"/bin/bash", script, (dir / "theirs").string(), "--ca-name", "another CA"}, (dir / "theirs.log").string()).wait(120), 0));
    const auto span = dir / "span.yaml";
    std::ofstream(span) << "name: secure\ndds: {domain_id: 36}\ntime_step: 0.01\nsteps: 200\n"
                        << "motion: {kind: harmonic, dof: alpha, amplitude: 0.01, frequency_hz: 0.3, timeout_s: 3}\nsections:\n"
                        << "  - {id: 1, y: 0, deck: " << kConfig << "/decks/akashi.yaml, influence_length: 50, mean_wind_speed: 40}\n";
    const std::string secure = kConfig + "/dds/secure.xml", plain = kConfig + "/dds/loopback.xml";
    const std::string ours = (dir / "ours").string(), theirs = (dir / "theirs").string();
    Process section(as(ours, "section", secure, {kBin + "/windloads-section", "--span", span.string(), "--section", "1"}),
                    (dir / "section.log").string());
    // The monitor under its own role (read permissions only) watches the whole session.
    Process monitor(as(ours, "monitor", secure, {kBin + "/windloads-monitor", "--span", span.string(), "--listen", "127.0.0.1:0"}),
                    (dir / "monitor.log").string());
    // Once it hears the section, its handshake with it is done (seconds on a busy machine): from
    // then on it can receive the section's loads.
    ASSERT_TRUE(test_support::eventually([&] { return monitor.log().find("windloads-monitor: section 1 alive") != std::string::npos; }, 120))
        << monitor.log();
    auto motion = [&](const std::string& certs, const std::string& role, const std::string& config, const std::string& name) {
        Process m(as(certs, role, config, {kBin + "/windloads-motion", "--span", span.string(), "--quiet"}), (dir / (name + ".log")).string());
        const auto st = m.wait(120);
        return std::make_pair(st, m.log());
    };
    // A certificate from another CA: authentication fails, the section never answers.
    auto [other_ca, other_log] = motion(theirs, "motion", secure, "other_ca");
    EXPECT_TRUE(Process::exited_with(other_ca, 3)) << other_log;
    // Our CA, but the recorder's permissions: writing Motion is refused.
    auto [no_write, no_write_log] = motion(ours, "recorder", secure, "no_write");
    EXPECT_TRUE(Process::exited_with(no_write, 1)) << no_write_log;
    EXPECT_NE(no_write_log.find("Not Allowed By Security"), std::string::npos) << no_write_log;
    // The monitor's identity may not write either.
    auto [monitor_write, monitor_write_log] = motion(ours, "monitor", secure, "monitor_write");
    EXPECT_TRUE(Process::exited_with(monitor_write, 1)) << monitor_write_log;
    EXPECT_NE(monitor_write_log.find("Not Allowed By Security"), std::string::npos) << monitor_write_log;
    // No security at all: nothing to discover.
    auto [insecure, insecure_log] = motion(ours, "motion", plain, "insecure");
    EXPECT_TRUE(Process::exited_with(insecure, 3)) << insecure_log;
    // The rightful motion source: every step answered; the section saw its 200 samples and no others.
    auto [ok, ok_log] = motion(ours, "motion", secure, "ok");
    ASSERT_TRUE(Process::exited_with(ok, 0)) << ok_log;
    ASSERT_TRUE(Process::exited_with(section.wait(60), 0)) << section.log();
    EXPECT_NE(section.log().find("windloads-section 1: 200 samples"), std::string::npos) << section.log();
    // The monitor, under its role, read the rightful run's loads (and no other: the intruders made
    // none).  Its readers are best effort: on a busy machine it may miss some (under security its
    // receiving costs ~1.7 ms per load), never more than the run had.
    monitor.signal(SIGTERM);
    ASSERT_TRUE(Process::exited_with(monitor.wait(30), 0)) << monitor.log();
    long long steps_seen = -1, loads_seen = -1;
    const auto line = monitor.log().find("windloads-monitor: steps=");
    ASSERT_NE(line, std::string::npos) << monitor.log();
    ASSERT_EQ(std::sscanf(monitor.log().c_str() + line, "windloads-monitor: steps=%lld loads=%lld", &steps_seen, &loads_seen), 2);
    EXPECT_GE(loads_seen, 1) << monitor.log();
    EXPECT_LE(loads_seen, 200) << monitor.log();
    EXPECT_LE(steps_seen, 200) << monitor.log();
    fs::remove_all(dir);
}

// Material made before the SectionSummary topic (its section role may not publish it): the section
// says so once and serves every step; only a monitor would miss it.  The permissions are those of
// make_certs.sh with the topic taken out of the section's grant, signed again by the same CA.
TEST(Security, ASectionWithoutPermissionForItsSummariesServesItsLoads) {
    const fs::path dir = fs::temp_directory_path() / ("windloads_sec_old_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string script = std::string(WINDLOADS_SOURCE_DIR) + "/launch_scripts/make_certs.sh";
    const std::string certs = (dir / "old").string();
    ASSERT_TRUE(Process::exited_with(Process({"/bin/bash", script, certs}, (dir / "certs.log").string()).wait(120), 0));
    const fs::path permissions = dir / "old" / "permissions.xml";
    std::string xml;
    {
        std::ifstream in(permissions);
        xml.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    const std::string granted = "<topic>windloads_summary</topic><topic>windloads_heartbeat</topic></topics><partitions><partition>*</partition></partitions></publish>";
    const auto at = xml.find(granted);
    ASSERT_NE(at, std::string::npos) << "the section's publish rule names windloads_summary";
    xml.erase(at, std::string("<topic>windloads_summary</topic>").size());
    std::ofstream(permissions) << xml;
    ASSERT_TRUE(Process::exited_with(
        Process({"/usr/bin/openssl", "smime", "-sign", "-in", permissions.string(), "-text", "-out", (dir / "old" / "permissions.p7s").string(),
                 "-signer", (dir / "old" / "ca_cert.pem").string(), "-inkey", (dir / "old" / "ca_key.pem").string()},
                (dir / "sign.log").string())
            .wait(60),
        0));
    const auto span = dir / "span.yaml";
    std::ofstream(span) << "name: old material\ndds: {domain_id: 37}\ntime_step: 0.01\nsteps: 200\n"
                        << "motion: {kind: harmonic, dof: alpha, amplitude: 0.01, frequency_hz: 0.3, timeout_s: 60}\nsections:\n"
                        << "  - {id: 1, y: 0, deck: " << kConfig << "/decks/akashi.yaml, influence_length: 50, mean_wind_speed: 40}\n";
    const std::string secure = kConfig + "/dds/secure.xml";
    Process section(as(certs, "section", secure, {kBin + "/windloads-section", "--span", span.string(), "--section", "1"}),
                    (dir / "section.log").string());
    Process motion(as(certs, "motion", secure, {kBin + "/windloads-motion", "--span", span.string(), "--quiet"}), (dir / "motion.log").string());
    ASSERT_TRUE(Process::exited_with(motion.wait(120), 0)) << motion.log() << section.log();
    ASSERT_TRUE(Process::exited_with(section.wait(60), 0)) << section.log();
    EXPECT_NE(section.log().find("no SectionSummary writer"), std::string::npos) << section.log();
    EXPECT_NE(section.log().find("Not Allowed By Security"), std::string::npos) << section.log();
    EXPECT_NE(section.log().find("windloads-section 1: 200 samples"), std::string::npos) << section.log();
    fs::remove_all(dir);
}
