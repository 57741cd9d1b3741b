#include "framework/metrics/atomic_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "test_dir.h"

namespace shadowlab::metrics {
namespace {

using AtomicFile = testing::TempDirTest;

std::string readAll(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST_F(AtomicFile, WritesAndReplaces) {
    const auto path = m_dir / "stats.json";
    writeTextFileAtomic(path, "{\"a\": 1}\n");
    EXPECT_EQ(readAll(path), "{\"a\": 1}\n");
    writeTextFileAtomic(path, "second");
    EXPECT_EQ(readAll(path), "second");
    writeTextFileAtomic(path, "");
    EXPECT_EQ(readAll(path), "");
    EXPECT_EQ(listFiles(), std::vector<std::string>{"stats.json"});
}

TEST_F(AtomicFile, MissingFolderThrowsNamingPathAndLeavesNothing) {
    const auto path = m_dir / "no_such_folder" / "report.html";
    try {
        writeTextFileAtomic(path, "x");
        FAIL() << "expected an exception";
    } catch (const std::runtime_error& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find(path.string()), std::string::npos) << msg;
        EXPECT_NE(msg.find("does not exist"), std::string::npos) << msg;
        EXPECT_EQ(msg.back(), '.') << msg;  // one sentence, no trailing newline
        EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_FALSE(std::filesystem::exists(atomicTempPath(path)));
    EXPECT_TRUE(listFiles().empty());
}

TEST_F(AtomicFile, FailingWriterKeepsOldFileAndRemovesTemp) {
    const auto path = m_dir / "keep.txt";
    writeTextFileAtomic(path, "old");
    EXPECT_THROW(writeFileAtomic(path, "test file",
                                 [](const std::filesystem::path& tmp) {
                                     std::ofstream(tmp) << "half";
                                     throw std::runtime_error("simulated failure");
                                 }),
                 std::runtime_error);
    EXPECT_EQ(readAll(path), "old");
    EXPECT_EQ(listFiles(), std::vector<std::string>{"keep.txt"});
}

TEST_F(AtomicFile, UnwritableFolderThrows) {
    if (::geteuid() == 0) GTEST_SKIP() << "root ignores folder permissions";
    const auto locked = m_dir / "locked";
    std::filesystem::create_directory(locked);
    ::chmod(locked.c_str(), 0500);
    const auto path = locked / "out.txt";
    try {
        writeTextFileAtomic(path, "x");
        ADD_FAILURE() << "expected an exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
    ::chmod(locked.c_str(), 0700);
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_FALSE(std::filesystem::exists(atomicTempPath(path)));
}

TEST_F(AtomicFile, UncreatableFileThrowsEvenAsRoot) {
    // /proc exists but refuses new files for every user, root included.
    const std::filesystem::path path = "/proc/shadowlab_atomic_test.txt";
    const std::string msg = [&] {
        try {
            writeTextFileAtomic(path, "x");
        } catch (const std::runtime_error& e) {
            return std::string(e.what());
        }
        return std::string("<no exception>");
    }();
    EXPECT_EQ(msg.rfind("cannot write text file '" + path.string() + "': ", 0), 0u) << msg;
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_FALSE(std::filesystem::exists(atomicTempPath(path)));
}

TEST_F(AtomicFile, PathThatIsAFolderThrows) {
    EXPECT_THROW(writeTextFileAtomic(m_dir, "x"), std::runtime_error);
    std::filesystem::create_directory(m_dir / "sub");
    EXPECT_THROW(writeTextFileAtomic(m_dir / "sub", "x"), std::runtime_error);
}

// Same folder, ".tmp" last, and this process's own name (host and pid), so that two processes
// writing one cache entry at once never rename each other's temporary.
TEST(AtomicTempPath, SameFolderWithTmpSuffixOwnedByThisProcess) {
    const std::filesystem::path tmp = atomicTempPath("/a/b/c.exr");
    EXPECT_EQ(tmp.parent_path(), std::filesystem::path("/a/b"));
    const std::string name = tmp.filename().string();
    EXPECT_EQ(name.rfind("c.exr.", 0), 0u) << name;
    EXPECT_EQ(tmp.extension(), ".tmp");
    EXPECT_NE(name.find("." + std::to_string(getpid()) + ".tmp"), std::string::npos) << name;
}

}  // namespace
}  // namespace shadowlab::metrics
