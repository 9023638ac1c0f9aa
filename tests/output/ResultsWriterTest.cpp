// Snapshots in fields.h5 hold the registered fields in global order, and fields.xmf describes them.
#include "OutputFixture.hpp"
#include "PlainHdf5.hpp"

#include "fracas/Errors.hpp"
#include "fracas/output/ResultsWriter.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace fracas::test {
namespace {

const std::vector<std::string> allOutput = {"velocity", "stress", "energy"};

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

// Every field dataset of snapshot `group` equals the known functions with `shift`.
void expectSnapshotValues(const std::string& h5, const std::string& group, double shift, const MeshData& mesh) {
  const auto velocity = readDoubles(h5, group + "/velocity");
  ASSERT_EQ(velocity.dims, (std::vector<hsize_t>{mesh.nodes.size(), 2}));
  for (size_t n = 0; n < mesh.nodes.size(); ++n)
    for (int c = 0; c < 2; ++c) EXPECT_EQ(velocity.values[2 * n + c], velocityValue(n, c, shift)) << group << " node " << n;

  const auto stress = readDoubles(h5, group + "/stress");
  ASSERT_EQ(stress.dims, (std::vector<hsize_t>{mesh.triangles.size(), 3}));
  for (size_t e = 0; e < mesh.triangles.size(); ++e)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(stress.values[3 * e + c], stressValue(e, c, shift)) << group << " element " << e;

  const auto energy = readDoubles(h5, group + "/energy");
  ASSERT_EQ(energy.dims, (std::vector<hsize_t>{1, 2}));
  EXPECT_EQ(energy.values, (std::vector<double>{energyValue(0, shift), energyValue(1, shift)}));

  // The copies that ParaView reads: each stress component alone, and the velocity padded to three.
  const char* components[] = {"xx", "yy", "xy"};
  for (int c = 0; c < 3; ++c) {
    const auto column = readDoubles(h5, group + "/paraview/stress_" + components[c]);
    ASSERT_EQ(column.dims, (std::vector<hsize_t>{mesh.triangles.size(), 1}));
    for (size_t e = 0; e < mesh.triangles.size(); ++e) EXPECT_EQ(column.values[e], stressValue(e, c, shift));
  }
  EXPECT_EQ(readDoubles(h5, group + "/paraview/energy_strain").values, std::vector<double>{energyValue(1, shift)});
  const auto padded = readDoubles(h5, group + "/paraview/velocity");
  ASSERT_EQ(padded.dims, (std::vector<hsize_t>{mesh.nodes.size(), 3}));
  for (size_t n = 0; n < mesh.nodes.size(); ++n) {
    EXPECT_EQ(padded.values[3 * n], velocityValue(n, 0, shift));
    EXPECT_EQ(padded.values[3 * n + 1], velocityValue(n, 1, shift));
    EXPECT_EQ(padded.values[3 * n + 2], 0.0);
  }
}

TEST(ResultsWriter, SnapshotsHoldTheFieldsInGlobalOrder) {
  const MeshData mesh = gridMesh(3, 2);
  FieldFixture fixture(mesh, worldComm());
  SharedTempDir dir(*worldComm(), "snapshots");
  ResultsWriter writer(fixture.disc, fixture.registry, dir.path(), allOutput);
  fixture.setState(0.0);
  writer.writeSnapshot(10, 0.5);
  fixture.setState(1.0);
  writer.writeSnapshot(20, 1.25);
  EXPECT_EQ(writer.numSnapshots(), 2);
  if (fixture.disc.rank() != 0) return;

  const std::string h5 = dir.path() + "/fields.h5";
  std::vector<hsize_t> dims;
  const auto triangles = readInt64s(h5, "/mesh/triangles", dims);
  ASSERT_EQ(dims, (std::vector<hsize_t>{12, 3}));
  for (size_t e = 0; e < 12; ++e)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(triangles[3 * e + c], mesh.triangles[e][c]);
  const auto coordinates = readDoubles(h5, "/mesh/coordinates");
  ASSERT_EQ(coordinates.dims, (std::vector<hsize_t>{12, 2}));
  for (size_t n = 0; n < 12; ++n)
    for (int c = 0; c < 2; ++c) EXPECT_EQ(coordinates.values[2 * n + c], mesh.nodes[n][c]);

  EXPECT_EQ(groupMembers(h5, "/snapshots"), (std::vector<std::string>{"000000", "000001"}));
  EXPECT_EQ(readInt64Attribute(h5, "/snapshots/000000", "step"), 10);
  EXPECT_EQ(readDoubleAttribute(h5, "/snapshots/000000", "time"), 0.5);
  EXPECT_EQ(readInt64Attribute(h5, "/snapshots/000001", "step"), 20);
  EXPECT_EQ(readDoubleAttribute(h5, "/snapshots/000001", "time"), 1.25);
  expectSnapshotValues(h5, "/snapshots/000000", 0.0, mesh);
  expectSnapshotValues(h5, "/snapshots/000001", 1.0, mesh);

  EXPECT_EQ(readStringAttribute(h5, "/snapshots/000000/stress", "unit"), std::vector<std::string>{"Pa"});
  EXPECT_EQ(readStringAttribute(h5, "/snapshots/000000/stress", "components"),
            (std::vector<std::string>{"xx", "yy", "xy"}));
  EXPECT_EQ(readStringAttribute(h5, "/snapshots/000000/velocity", "components"),
            (std::vector<std::string>{"x", "y"}));
  EXPECT_FALSE(hasObject(h5, "/snapshots/000000/damage"));  // checkpoint-only, not asked for
}

TEST(ResultsWriter, XdmfDescribesEverySnapshotWithExistingDatasets) {
  const MeshData mesh = gridMesh(3, 2);
  FieldFixture fixture(mesh, worldComm());
  SharedTempDir dir(*worldComm(), "xdmf");
  ResultsWriter writer(fixture.disc, fixture.registry, dir.path(), allOutput);
  writer.writeSnapshot(10, 0.5);
  writer.writeSnapshot(20, 1.25);
  if (fixture.disc.rank() != 0) return;

  const std::string xmf = readText(dir.path() + "/fields.xmf");
  EXPECT_EQ(xmf.rfind("<?xml", 0), 0u);
  EXPECT_EQ(count(xmf, "<Grid "), 3u);  // the temporal collection and one per snapshot
  EXPECT_EQ(count(xmf, "</Grid>"), 3u);
  EXPECT_EQ(count(xmf, "CollectionType=\"Temporal\""), 1u);
  EXPECT_EQ(count(xmf, "GridType=\"Uniform\""), 2u);
  EXPECT_EQ(count(xmf, "<Time Value=\"0.5\"/>"), 1u);
  EXPECT_EQ(count(xmf, "<Time Value=\"1.25\"/>"), 1u);
  EXPECT_EQ(count(xmf, "TopologyType=\"Triangle\" NumberOfElements=\"12\""), 2u);
  EXPECT_EQ(count(xmf, "GeometryType=\"XY\""), 2u);
  EXPECT_EQ(count(xmf, "Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\""), 2u);
  for (const char* component : {"stress_xx", "stress_yy", "stress_xy"})
    EXPECT_EQ(count(xmf, "Name=\"" + std::string(component) + "\" AttributeType=\"Scalar\" Center=\"Cell\""), 2u);
  EXPECT_EQ(count(xmf, "Name=\"energy_kinetic\" AttributeType=\"Scalar\" Center=\"Grid\""), 2u);
  EXPECT_EQ(count(xmf, "<DataItem"), count(xmf, "</DataItem>"));

  // Every heavy-data reference names a dataset of fields.h5 of the stated dimensions.
  const std::regex reference("<DataItem Dimensions=\"(\\d+) (\\d+)\"[^>]*Format=\"HDF\">fields\\.h5:([^<]+)</DataItem>");
  size_t references = 0;
  for (auto it = std::sregex_iterator(xmf.begin(), xmf.end(), reference); it != std::sregex_iterator(); ++it) {
    ++references;
    const std::string path = (*it)[3];
    ASSERT_TRUE(isDataset(dir.path() + "/fields.h5", path)) << path;
    const auto data = readDoubles(dir.path() + "/fields.h5", path);
    EXPECT_EQ(data.dims, (std::vector<hsize_t>{std::stoull((*it)[1]), std::stoull((*it)[2])})) << path;
  }
  // Per snapshot: topology, geometry, velocity, three stress and two energy components.
  EXPECT_EQ(references, 2u * 8u);
  EXPECT_FALSE(std::filesystem::exists(dir.path() + "/fields.xmf.tmp"));
}

TEST(ResultsWriter, UnknownOrNonOutputFieldIsAnInputErrorListingTheOutputFields) {
  const MeshData mesh = gridMesh(3, 2);
  FieldFixture fixture(mesh, worldComm());
  SharedTempDir dir(*worldComm(), "unknown");
  try {
    ResultsWriter(fixture.disc, fixture.registry, dir.path(), {"velocity", "pressure"});
    FAIL() << "an unknown field was accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("pressure"), std::string::npos) << message;
    EXPECT_NE(message.find("velocity, stress, energy"), std::string::npos) << message;
    EXPECT_EQ(message.find("damage"), std::string::npos) << message;
  }
  EXPECT_THROW(ResultsWriter(fixture.disc, fixture.registry, dir.path(), {"damage"}), InputError);
  EXPECT_THROW(ResultsWriter(fixture.disc, fixture.registry, dir.path(), {"stress", "stress"}), InputError);
}

TEST(ResultsWriter, ResumeDropsTheSnapshotsAfterTheRestartStep) {
  const MeshData mesh = gridMesh(3, 2);
  FieldFixture fixture(mesh, worldComm());
  SharedTempDir dir(*worldComm(), "resume");
  {
    ResultsWriter writer(fixture.disc, fixture.registry, dir.path(), allOutput);
    for (long step : {10, 20, 30}) {
      fixture.setState(step);
      writer.writeSnapshot(step, step * 0.125);
    }
  }
  ResultsWriter resumed(fixture.disc, fixture.registry, dir.path(), allOutput, 20);
  EXPECT_EQ(resumed.numSnapshots(), 2);
  fixture.setState(25);
  resumed.writeSnapshot(25, 3.125);
  if (fixture.disc.rank() != 0) return;

  const std::string h5 = dir.path() + "/fields.h5";
  EXPECT_EQ(groupMembers(h5, "/snapshots"), (std::vector<std::string>{"000000", "000001", "000002"}));
  EXPECT_EQ(readInt64Attribute(h5, "/snapshots/000001", "step"), 20);
  EXPECT_EQ(readInt64Attribute(h5, "/snapshots/000002", "step"), 25);
  expectSnapshotValues(h5, "/snapshots/000001", 20.0, mesh);
  expectSnapshotValues(h5, "/snapshots/000002", 25.0, mesh);
  const std::string xmf = readText(dir.path() + "/fields.xmf");
  EXPECT_EQ(count(xmf, "GridType=\"Uniform\""), 3u);
  EXPECT_EQ(count(xmf, "<Time Value=\"3.75\"/>"), 0u);  // the dropped snapshot of step 30
  EXPECT_EQ(count(xmf, "<Time Value=\"3.125\"/>"), 1u);
  EXPECT_EQ(count(xmf, "/snapshots/000003"), 0u);
}

TEST(ResultsWriter, ResumeBeforeAnySnapshotStartsTheNumberingAgain) {
  const MeshData mesh = gridMesh(3, 2);
  FieldFixture fixture(mesh, worldComm());
  SharedTempDir dir(*worldComm(), "resume-empty");
  {
    ResultsWriter writer(fixture.disc, fixture.registry, dir.path(), allOutput);
    writer.writeSnapshot(10, 1.0);
  }
  ResultsWriter resumed(fixture.disc, fixture.registry, dir.path(), allOutput, 5);
  EXPECT_EQ(resumed.numSnapshots(), 0);
  if (fixture.disc.rank() == 0) {
    EXPECT_TRUE(groupMembers(dir.path() + "/fields.h5", "/snapshots").empty());
    EXPECT_FALSE(std::filesystem::exists(dir.path() + "/fields.xmf"));  // it would name a dropped snapshot
  }
}

TEST(ResultsWriter, ResumeOnAnotherMeshOrWithoutAFileIsAnInputError) {
  const MeshData mesh = gridMesh(3, 2);
  FieldFixture fixture(mesh, worldComm());
  SharedTempDir dir(*worldComm(), "resume-mesh");
  EXPECT_THROW(ResultsWriter(fixture.disc, fixture.registry, dir.path(), allOutput, 0), InputError);
  ResultsWriter(fixture.disc, fixture.registry, dir.path(), allOutput).writeSnapshot(1, 0.1);
  const MeshData other = gridMesh(2, 2);
  FieldFixture otherFixture(other, worldComm());
  EXPECT_THROW(ResultsWriter(otherFixture.disc, otherFixture.registry, dir.path(), allOutput, 0), InputError);
}

TEST(ResultsWriter, ASnapshotSucceedsWhileSomeoneReadsTheFile) {
  const MeshData mesh = gridMesh(3, 2);
  FieldFixture fixture(mesh, worldComm());
  SharedTempDir dir(*worldComm(), "reader");
  ResultsWriter writer(fixture.disc, fixture.registry, dir.path(), allOutput);
  const std::string h5 = dir.path() + "/fields.h5";
  int reader = -1;
  if (fixture.disc.rank() == 0) {  // the shared lock an HDF5 reader such as ParaView or h5py holds
    reader = ::open(h5.c_str(), O_RDONLY);
    ASSERT_GE(reader, 0);
    ASSERT_EQ(::flock(reader, LOCK_SH | LOCK_NB), 0);
  }
  EXPECT_NO_THROW(writer.writeSnapshot(1, 0.125));
  if (fixture.disc.rank() == 0) {
    ::close(reader);
    EXPECT_EQ(groupMembers(h5, "/snapshots"), std::vector<std::string>{"000000"});
  }
}

TEST(ResultsWriter, AFileHdf5CannotUseIsARunErrorNamingIt) {
  const MeshData mesh = gridMesh(3, 2);
  FieldFixture fixture(mesh, worldComm());
  SharedTempDir dir(*worldComm(), "broken");
  ResultsWriter writer(fixture.disc, fixture.registry, dir.path(), allOutput);
  const std::string h5 = dir.path() + "/fields.h5";
  if (fixture.disc.rank() == 0) std::ofstream(h5) << "not an HDF5 file";
  testing::internal::CaptureStderr();
  try {
    writer.writeSnapshot(1, 0.125);
    ADD_FAILURE() << "a broken file was written to";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find(h5), std::string::npos) << e.what();
  }
  const std::string printed = testing::internal::GetCapturedStderr();
  EXPECT_EQ(printed.find("HDF5-DIAG"), std::string::npos) << printed;  // HDF5's own stack print stays off
}

}  // namespace
}  // namespace fracas::test
