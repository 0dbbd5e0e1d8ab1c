// The files other tools read: a particle snapshot read back with VTK's own XML reader (what
// ParaView uses) has the contract's point arrays, and the reader reports its time (TimeValue); the
// membrane polyline has its point data; a .pvd lists every snapshot as soon as it is written;
// results.h5 read back with the HDF5 library has the datasets and attributes written, its text as
// variable-length UTF-8 (what h5py returns as str); nothing is left under a temporary name.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkInformation.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <fstream>
#include <sstream>
#include <vector>

#include "studies/harness/hdf5_file.h"
#include "studies/harness/vtk_snapshot.h"

namespace fs = std::filesystem;

namespace {

sph::Particles three_particles() {
  sph::Particles p;
  p.add(sph::Kind::fluid, 1e-6, 2e-6, 1e-9, 1000.0, 1e-3);
  p.add(sph::Kind::wall, 3e-6, -1e-6, 1e-9, 1001.0, 1e-3);
  p.add(sph::Kind::cytoplasm, 5e-6, 4e-6, 1e-9, 1002.0, 1e-3);
  p.vx = {0.1, 0.0, -0.2};
  p.vy = {0.3, 0.0, 0.4};
  p.p = {1.0, 2.0, 3.0};
  return p;
}

TEST(ParticleSnapshot, ReadsBackWithVtkWithTheContractArrays) {
  const std::string path = ::testing::TempDir() + "/snapshot.vtp";
  fs::remove(path);
  studies::write_particle_snapshot(path, three_particles(), 0.0225);
  EXPECT_FALSE(fs::exists(path + ".part"));
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* data = reader->GetOutput();
  ASSERT_EQ(data->GetNumberOfPoints(), 3);
  EXPECT_EQ(data->GetNumberOfVerts(), 3);
  double x[3];
  data->GetPoint(2, x);
  EXPECT_DOUBLE_EQ(x[0], 5e-6);
  EXPECT_DOUBLE_EQ(x[1], 4e-6);
  vtkPointData* point_data = data->GetPointData();
  vtkDataArray* velocity = point_data->GetArray("velocity");
  ASSERT_NE(velocity, nullptr);
  EXPECT_EQ(velocity->GetNumberOfComponents(), 3);
  EXPECT_DOUBLE_EQ(velocity->GetComponent(2, 0), -0.2);
  EXPECT_DOUBLE_EQ(velocity->GetComponent(2, 1), 0.4);
  EXPECT_DOUBLE_EQ(point_data->GetArray("density")->GetComponent(1, 0), 1001.0);
  EXPECT_DOUBLE_EQ(point_data->GetArray("pressure")->GetComponent(2, 0), 3.0);
  EXPECT_EQ(point_data->GetArray("kind")->GetComponent(1, 0), 1.0);
  EXPECT_EQ(point_data->GetArray("kind")->GetComponent(2, 0), 3.0);
  EXPECT_EQ(point_data->GetArray("id")->GetComponent(2, 0), 2.0);
  for (const char* name : {"TimeValue", "TIME"}) {
    vtkDataArray* time = data->GetFieldData()->GetArray(name);
    ASSERT_NE(time, nullptr) << name;
    EXPECT_DOUBLE_EQ(time->GetComponent(0, 0), 0.0225) << name;
  }
}

TEST(ParticleSnapshot, WithSeveralCellsCarriesEachParticlesCell) {
  const std::string path = ::testing::TempDir() + "/cells.vtp";
  auto cell_array = [&](const sph::Particles& p) -> std::vector<double> {
    fs::remove(path);
    studies::write_particle_snapshot(path, p, 0.5);
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkDataArray* cell = reader->GetOutput()->GetPointData()->GetArray("cell");
    std::vector<double> values;
    for (vtkIdType i = 0; cell && i < cell->GetNumberOfTuples(); ++i) values.push_back(cell->GetComponent(i, 0));
    return values;
  };
  sph::Particles p = three_particles();
  EXPECT_TRUE(cell_array(p).empty()) << "one cell: no cell array";
  const std::size_t i = p.add(sph::Kind::membrane, 6e-6, 4e-6, 1e-9, 1000.0, 1e-3);
  p.cell[i] = 1;
  EXPECT_EQ(cell_array(p), (std::vector<double>{-1.0, -1.0, 0.0, 1.0}));
}

// VTK's XML readers (and ParaView's, built on them) take a file's time from its field data
// `TimeValue` and report it as the pipeline's time steps.
TEST(ParticleSnapshot, ItsTimeIsWhatVtksReaderReports) {
  const std::string path = ::testing::TempDir() + "/snapshot_time.vtp";
  studies::write_particle_snapshot(path, three_particles(), 0.0375);
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  vtkInformation* information = reader->GetOutputInformation(0);
  ASSERT_TRUE(information->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  ASSERT_EQ(information->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()), 1);
  EXPECT_DOUBLE_EQ(information->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS())[0], 0.0375);
}

// A square of side 2 with rest edges of 1: every edge at strain 1; the point data read back.
TEST(MembraneSnapshot, IsAClosedPolylineWithVelocityStrainAndId) {
  const std::string path = ::testing::TempDir() + "/membrane.vtp";
  studies::MembraneSnapshot m;
  m.contour.x = {0.0, 2.0, 2.0, 0.0};
  m.contour.y = {0.0, 0.0, 2.0, 2.0};
  m.velocity = {{1.0, 0.0}, {0.0, 1.0}, {-1.0, 0.0}, {0.0, -1.0}};
  m.rest_length = {1.0, 1.0, 2.0, 4.0};  // strains 1, 1, 0, -0.5 of edges 0..3
  m.id = {10, 11, 12, 13};
  studies::write_membrane_snapshot(path, m, 0.5);
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* data = reader->GetOutput();
  ASSERT_EQ(data->GetNumberOfPoints(), 4);
  ASSERT_EQ(data->GetNumberOfLines(), 1);
  vtkPointData* point_data = data->GetPointData();
  ASSERT_NE(point_data->GetArray("strain"), nullptr);
  // Point k averages edges k - 1 and k.
  EXPECT_DOUBLE_EQ(point_data->GetArray("strain")->GetComponent(0, 0), 0.5 * (-0.5 + 1.0));
  EXPECT_DOUBLE_EQ(point_data->GetArray("strain")->GetComponent(1, 0), 1.0);
  EXPECT_DOUBLE_EQ(point_data->GetArray("strain")->GetComponent(2, 0), 0.5);
  EXPECT_DOUBLE_EQ(point_data->GetArray("strain")->GetComponent(3, 0), 0.5 * (0.0 - 0.5));
  EXPECT_DOUBLE_EQ(point_data->GetArray("velocity")->GetComponent(2, 0), -1.0);
  EXPECT_DOUBLE_EQ(point_data->GetArray("velocity")->GetComponent(3, 1), -1.0);
  EXPECT_EQ(point_data->GetArray("id")->GetComponent(3, 0), 13.0);
  // Closed: the line runs through the four points and back to the first.
  vtkNew<vtkIdList> line;
  data->GetLines()->InitTraversal();
  data->GetLines()->GetNextCell(line);
  ASSERT_EQ(line->GetNumberOfIds(), 5);
  EXPECT_EQ(line->GetId(4), line->GetId(0));
  // A point without its velocity is refused.
  m.velocity.pop_back();
  EXPECT_THROW(studies::write_membrane_snapshot(path, m, 0.5), std::invalid_argument);
}

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(PvdCollection, ListsEverySnapshotAsSoonAsItIsAdded) {
  const std::string path = ::testing::TempDir() + "/run.pvd";
  fs::remove(path);
  studies::PvdCollection pvd(path);
  pvd.add(0.0225, "run_t0.vtp");
  // A run stopped here (unstable, killed) leaves a collection of what it wrote.
  const std::string first = text_of(path);
  EXPECT_NE(first.find("<DataSet timestep=\"0.022499999999999999\" group=\"\" part=\"0\" file=\"run_t0.vtp\"/>"),
            std::string::npos)
      << first;
  EXPECT_NE(first.find("</VTKFile>"), std::string::npos);
  pvd.add(1.0, "run_t1.vtp");
  const std::string second = text_of(path);
  EXPECT_NE(second.find("file=\"run_t0.vtp\""), std::string::npos);
  EXPECT_NE(second.find("timestep=\"1\""), std::string::npos);
  EXPECT_FALSE(fs::exists(path + ".part"));
}

TEST(ParticleSnapshot, CarriesExtraPointArraysBesideTheContractOnes) {
  const std::string path = ::testing::TempDir() + "/snapshot_extra.vtp";
  fs::remove(path);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  studies::write_particle_snapshot(path, three_particles(), 0.5,
                                   {{"velocity_fem", 3, {0.1, 0.2, 0.0, nan, nan, nan, 0.3, 0.4, 0.0}},
                                    {"weight", 1, {1.0, 2.0, 3.0}}});
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPointData* point_data = reader->GetOutput()->GetPointData();
  ASSERT_NE(point_data->GetArray("velocity_fem"), nullptr);
  EXPECT_EQ(point_data->GetArray("velocity_fem")->GetNumberOfComponents(), 3);
  EXPECT_DOUBLE_EQ(point_data->GetArray("velocity_fem")->GetComponent(2, 1), 0.4);
  EXPECT_TRUE(std::isnan(point_data->GetArray("velocity_fem")->GetComponent(1, 0)));  // a wall: not compared
  EXPECT_DOUBLE_EQ(point_data->GetArray("weight")->GetComponent(1, 0), 2.0);
  ASSERT_NE(point_data->GetArray("velocity"), nullptr);
  // Too few values for the particles: refused before anything is written.
  fs::remove(path);
  EXPECT_THROW(studies::write_particle_snapshot(path, three_particles(), 0.5, {{"bad", 2, {1.0, 2.0}}}),
               std::invalid_argument);
  EXPECT_FALSE(fs::exists(path));
}

TEST(Hdf5File, ReadsBackWithTheHdf5Library) {
  const std::string path = ::testing::TempDir() + "/results.h5";
  fs::remove(path);
  {
    studies::Hdf5File h5(path);
    h5.write("poiseuille/n040/t0", "u_sph", std::vector<double>{1.0, 2.5, -3.0});
    h5.write("poiseuille/n040", "steps", std::vector<long>{7, 8});
    h5.attribute("poiseuille/n040/t0", "time_s", 0.0225);
    h5.attribute("poiseuille", "reference", std::string("series"));
    EXPECT_FALSE(fs::exists(path));  // published only on close
    h5.close();
  }
  EXPECT_FALSE(fs::exists(path + ".part"));
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const hid_t set = H5Dopen2(file, "poiseuille/n040/t0/u_sph", H5P_DEFAULT);
  ASSERT_GE(set, 0);
  std::vector<double> values(3);
  ASSERT_GE(H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0);
  EXPECT_EQ(values, (std::vector<double>{1.0, 2.5, -3.0}));
  H5Dclose(set);
  const hid_t group = H5Gopen2(file, "poiseuille/n040/t0", H5P_DEFAULT);
  const hid_t attribute = H5Aopen(group, "time_s", H5P_DEFAULT);
  double time = 0.0;
  H5Aread(attribute, H5T_NATIVE_DOUBLE, &time);
  EXPECT_DOUBLE_EQ(time, 0.0225);
  H5Aclose(attribute);
  H5Gclose(group);
  // Text: a variable-length string in UTF-8, which h5py reads as str (a fixed-length ASCII one it
  // returns as bytes); read back by the project's reader too.
  const hid_t text = H5Aopen_by_name(file, "poiseuille", "reference", H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(text, 0);
  const hid_t type = H5Aget_type(text);
  EXPECT_EQ(H5Tget_class(type), H5T_STRING);
  EXPECT_GT(H5Tis_variable_str(type), 0);
  EXPECT_EQ(H5Tget_cset(type), H5T_CSET_UTF8);
  H5Tclose(type);
  H5Aclose(text);
  H5Fclose(file);
  EXPECT_EQ(studies::Hdf5Reader(path).text_attribute("poiseuille", "reference"), "series");
}

// Text that is not ASCII survives the round trip (the units in a parameter's help, say).
TEST(Hdf5File, KeepsUtf8Text) {
  const std::string path = ::testing::TempDir() + "/utf8.h5";
  {
    studies::Hdf5File h5(path);
    h5.attribute("/", "unit", std::string("\u00b5m, \u03bc = 1.2e-3 Pa s"));
    h5.close();
  }
  EXPECT_EQ(studies::Hdf5Reader(path).text_attribute("/", "unit"), "\u00b5m, \u03bc = 1.2e-3 Pa s");
}

TEST(Hdf5File, LeavesNothingBehindWhenNotClosed) {
  const std::string path = ::testing::TempDir() + "/abandoned.h5";
  {
    studies::Hdf5File h5(path);
    h5.write("a", "b", std::vector<double>{1.0});
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".part"));
}

}  // namespace
