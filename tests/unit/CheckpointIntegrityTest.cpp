// A damaged checkpoint is recognised: cut short at any length, a bit
// flipped anywhere in it, emptied or replaced by something else, it is
// refused with a message naming the file and what is wrong (CheckpointDamaged
// for a damaged file); an intact one is read back whole, also in the previous
// format (no checksum), and the crash-safe writers leave no temporary file.
#include "TestSupport.hpp"

#include "demLib/AtomicFile.hpp"
#include "demLib/Error.hpp"
#include "demLib/System.hpp"
#include "demLib/VtkWriter.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

namespace
{

using demTest::Vec3;

// A settling column with contacts (so that the checkpoint holds a neighbour
// list and contact history), a few steps in
std::unique_ptr<dem::System> column()
{
    auto s = demTest::sievedColumn(demTest::simulation(Vec3(0, 0, -9.81), 1e-5));
    dem::InsertionParams ins;
    ins.group = "packing";
    ins.count = 40;
    ins.seed = 3;
    ins.region.radius = 0.04;
    ins.region.height = 0.06;
    s->insertRandom(ins);
    return s;
}

std::string readAll(const std::string& path)
{
    std::ifstream is(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
}

void writeAll(const std::string& path, const std::string& bytes)
{
    std::ofstream os(path, std::ios::binary | std::ios::trunc);
    os.write(bytes.data(), std::streamsize(bytes.size()));
}

bool exists(const std::string& path)
{
    return std::ifstream(path).good();
}

class CheckpointIntegrity : public ::testing::Test
{
protected:
    void SetUp() override
    {
        auto s = column();
        s->step(200);
        path_ = ::testing::TempDir() + "checkpointIntegrity_" + ::testing::UnitTest::GetInstance()->current_test_info()->name()
                + ".bin";
        s->writeCheckpoint(path_);
        bytes_ = readAll(path_);
        ASSERT_GT(bytes_.size(), 1000u);
        time_ = s->time();
        n_ = s->particles().size();
    }
    void TearDown() override { std::remove(path_.c_str()); }

    // The message of the CheckpointDamaged that reading (and verifying)
    // the file at path_ throws; fails the test if either does not throw it
    std::string damagedMessage()
    {
        std::string verifyWhat;
        try
        {
            dem::System::verifyCheckpoint(path_);
            ADD_FAILURE() << "verifyCheckpoint accepted a damaged file";
        }
        catch (const dem::CheckpointDamaged& e)
        {
            verifyWhat = e.what();
        }
        auto s = column();
        try
        {
            s->readCheckpoint(path_);
            ADD_FAILURE() << "readCheckpoint accepted a damaged file";
        }
        catch (const dem::CheckpointDamaged& e)
        {
            EXPECT_EQ(verifyWhat, e.what()) << "verify and read give different reasons";
            return e.what();
        }
        return "";
    }

    std::string path_;
    std::string bytes_;
    double time_ = 0;
    std::size_t n_ = 0;
};

} // namespace

TEST_F(CheckpointIntegrity, IntactFileIsReadBackAndNoTemporaryIsLeft)
{
    EXPECT_NO_THROW(dem::System::verifyCheckpoint(path_));
    auto s = column();
    s->readCheckpoint(path_);
    EXPECT_EQ(s->time(), time_);
    EXPECT_EQ(s->particles().size(), n_);
    EXPECT_FALSE(exists(dem::temporaryName(path_))) << dem::temporaryName(path_) << " left behind";
    // written again over itself: the same bytes
    s->writeCheckpoint(path_);
    EXPECT_EQ(readAll(path_), bytes_);
}

TEST_F(CheckpointIntegrity, CutInHalfIsRefusedAsTruncatedNamingTheFile)
{
    writeAll(path_, bytes_.substr(0, bytes_.size() / 2));
    const std::string what = damagedMessage();
    EXPECT_NE(what.find(path_), std::string::npos) << what;
    EXPECT_NE(what.find("truncated"), std::string::npos) << what;
    EXPECT_NE(what.find(std::to_string(bytes_.size())), std::string::npos) << "the length written: " << what;
}

TEST_F(CheckpointIntegrity, CutAtAnyLengthIsRefused)
{
    const std::size_t n = bytes_.size();
    for (std::size_t len : {std::size_t(0), std::size_t(1), std::size_t(7), std::size_t(8), std::size_t(15), std::size_t(23),
             std::size_t(24), std::size_t(25), std::size_t(100), n / 3, n - 8, n - 1})
    {
        SCOPED_TRACE("cut at " + std::to_string(len) + " of " + std::to_string(n) + " bytes");
        writeAll(path_, bytes_.substr(0, len));
        const std::string what = damagedMessage();
        EXPECT_NE(what.find(path_), std::string::npos) << what;
    }
}

TEST_F(CheckpointIntegrity, FlippedBitIsRefusedByTheChecksum)
{
    // a bit of a particle's state, far into the payload, and one in the
    // stored length and one in the stored checksum
    for (std::size_t at : {bytes_.size() / 2, bytes_.size() - 1, std::size_t(9), std::size_t(17)})
    {
        SCOPED_TRACE("bit flipped in byte " + std::to_string(at));
        std::string bad = bytes_;
        bad[at] = char(bad[at] ^ 0x10);
        writeAll(path_, bad);
        const std::string what = damagedMessage();
        EXPECT_NE(what.find(path_), std::string::npos) << what;
        if (at >= 24)
        {
            EXPECT_NE(what.find("checksum"), std::string::npos) << what;
        }
    }
}

TEST_F(CheckpointIntegrity, OtherFileIsNotACheckpoint)
{
    writeAll(path_, "FoamFile { version 2.0; }\n");
    auto s = column();
    try
    {
        s->readCheckpoint(path_);
        FAIL() << "a text file was read as a checkpoint";
    }
    catch (const dem::CheckpointDamaged& e)
    {
        FAIL() << "reported as damaged, not as another kind of file: " << e.what();
    }
    catch (const dem::IoError& e)
    {
        EXPECT_NE(std::string(e.what()).find(path_), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("not a demLib checkpoint"), std::string::npos) << e.what();
    }
}

TEST_F(CheckpointIntegrity, PreviousFormatIsStillRead)
{
    // format 4: magic DEMLIBC4 and the same payload, no length or checksum
    std::string old = "DEMLIBC4" + bytes_.substr(24);
    writeAll(path_, old);
    auto s = column();
    s->readCheckpoint(path_);
    EXPECT_EQ(s->time(), time_);
    EXPECT_EQ(s->particles().size(), n_);
    // and re-written in the current format, byte for byte the same file
    s->writeCheckpoint(path_);
    EXPECT_EQ(readAll(path_), bytes_);
    // cut short, it is still refused when read (parsed; without a length
    // or checksum, verifyCheckpoint cannot tell)
    writeAll(path_, old.substr(0, old.size() / 2));
    auto t = column();
    try
    {
        t->readCheckpoint(path_);
        FAIL() << "a cut checkpoint of format 4 was read";
    }
    catch (const dem::CheckpointDamaged& e)
    {
        EXPECT_NE(std::string(e.what()).find(path_), std::string::npos) << e.what();
    }
}

TEST(CrashSafeWrites, VtpAndPvdAreWholeAndLeaveNoTemporary)
{
    auto s = column();
    const std::string vtp = ::testing::TempDir() + "crashSafe_particles.vtp";
    const std::string pvd = ::testing::TempDir() + "crashSafe_particles.pvd";
    dem::writeVtp(vtp, *s);
    dem::PvdSeries series(pvd);
    series.add(0, "crashSafe_particles.vtp");
    const std::string v = readAll(vtp);
    const std::string p = readAll(pvd);
    EXPECT_NE(v.find("</VTKFile>"), std::string::npos);
    EXPECT_NE(p.find("</VTKFile>"), std::string::npos);
    EXPECT_FALSE(exists(dem::temporaryName(vtp)));
    EXPECT_FALSE(exists(dem::temporaryName(pvd)));
    std::remove(vtp.c_str());
    std::remove(pvd.c_str());
}

TEST(CrashSafeWrites, FailedWriteNamesTheFileAndLeavesNoTemporary)
{
    const std::string path = ::testing::TempDir() + "noSuchFolder_crashSafe/state.bin";
    try
    {
        dem::writeFileAtomically(path, "x");
        FAIL() << "wrote into a folder that does not exist";
    }
    catch (const dem::IoError& e)
    {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
}
