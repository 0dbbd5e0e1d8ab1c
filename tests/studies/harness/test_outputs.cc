// The files other tools read: a particle snapshot read back with VTK's own XML reader (what
// ParaView uses) has the contract's point arrays and TIME; results.h5 read back with the HDF5
// library has the datasets and attributes written; nothing is left under a temporary name.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <fstream>
#include <sstream>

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
  vtkDataArray* time = data->GetFieldData()->GetArray("TIME");
  ASSERT_NE(time, nullptr);
  EXPECT_DOUBLE_EQ(time->GetComponent(0, 0), 0.0225);
}

TEST(PvdCollection, ListsTheSnapshotsInTime) {
  const std::string path = ::testing::TempDir() + "/run.pvd";
  studies::PvdCollection pvd;
  pvd.add(0.0225, "run_t0.vtp");
  pvd.add(1.0, "run_t1.vtp");
  pvd.write(path);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("<DataSet timestep=\"0.022499999999999999\" group=\"\" part=\"0\" file=\"run_t0.vtp\"/>"),
            std::string::npos)
      << text.str();
  EXPECT_NE(text.str().find("timestep=\"1\""), std::string::npos);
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
  H5Fclose(file);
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
