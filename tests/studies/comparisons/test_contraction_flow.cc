// The study `contraction-flow` end to end: its quick variant (1 and 0.5 um, SPH against
// the deal.II reference on the same contraction) reaches the flow-rate bound at 0.5 um,
// its errors fall with resolution, and it writes the fields ParaView and h5py read; its bad inputs
// get exit code 2, a message that names them, nothing written.
#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/studies/harness/hdf5_read.h"
#include "tests/studies/harness/rbc_study_command.h"

namespace fs = std::filesystem;

namespace {

using namespace rbc_study_test;

TEST(ContractionFlowStudy, QuickVariantMeetsTheFlowRateBoundAndConverges) {
  const std::string output = fresh_folder("contraction_flow");
  const Outcome o = rbc_study("run contraction-flow --quick --output " + output);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  std::ifstream in(output + "/summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  ASSERT_EQ(s["runs"].size(), 2u);
  const auto& coarse = s["runs"][0];
  const auto& fine = s["runs"][1];
  EXPECT_DOUBLE_EQ(fine["spacing_m"].get<double>(), 0.5e-6);
  // SPH and deal.II flow rates within 2% at 0.5 um (the mean flux and every section's).
  EXPECT_LT(std::abs(fine["flow_rate_difference"].get<double>()), 0.02);
  for (const auto& profile : fine["profiles"]) EXPECT_LT(std::abs(profile["flow_rate_difference"].get<double>()), 0.02);
  // The flow is steady and the errors fall with resolution, the field's at about second order.
  EXPECT_LT(fine["steady_change"].get<double>(), 1e-3);
  EXPECT_GT(s["observed_orders"][0]["field_L2"].get<double>(), 1.5);
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_LT(fine["profiles"][k]["L2"].get<double>(), coarse["profiles"][k]["L2"].get<double>()) << k;
  EXPECT_LT(fine["field_errors"]["L2"].get<double>(), 0.02);
  // U_ref, the FE throat centreline velocity, near the lubrication estimate (0.6 mm/s).
  EXPECT_NEAR(s["reference_velocity_m_per_s"].get<double>(), 6.0e-4, 0.3e-4);

  // The per-particle comparison as ParaView reads it: the FE velocity and the error beside the particles.
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((output + "/vtk/sph_n010.vtp").c_str());
  reader->Update();
  vtkPointData* point_data = reader->GetOutput()->GetPointData();
  ASSERT_NE(point_data->GetArray("velocity_error"), nullptr);
  ASSERT_NE(point_data->GetArray("velocity_fem"), nullptr);
  EXPECT_TRUE(fs::exists(output + "/vtk/fem_contraction.vtu"));
  EXPECT_TRUE(fs::exists(output + "/vtk/fem_contraction.pvd"));  // the collections ParaView opens
  EXPECT_TRUE(fs::exists(output + "/vtk/sph_n010.pvd"));
  // results.h5: the profiles at their Gauss points and every compared particle.
  const std::string h5 = output + "/results.h5";
  EXPECT_EQ(read_dataset(h5, "sph/n010/profiles/x2/u_sph").size(), 32u);
  EXPECT_EQ(read_dataset(h5, "sph/n010/profiles/x2/u_fem").size(), 32u);
  EXPECT_EQ(read_dataset(h5, "sph/n010/field/u_fem").size(), fine["fluid_particles"].get<std::size_t>());
  EXPECT_TRUE(fs::exists(output + "/tables/flow_rate.md"));
  EXPECT_TRUE(fs::exists(output + "/tables/errors.md"));
  // The plots, made by postprocess/plot_contraction_flow.py where Debian's matplotlib and h5py are.
  if (std::system("/usr/bin/python3 -c 'import matplotlib, h5py' > /dev/null 2>&1") == 0) {
    EXPECT_TRUE(fs::exists(output + "/plots/profiles.png")) << o.output;
    EXPECT_TRUE(fs::exists(output + "/plots/convergence.pdf")) << o.output;
  } else {
    EXPECT_NE(o.output.find("plots: not made"), std::string::npos) << o.output;
  }
}

const std::string contraction_flow = "run contraction-flow --quick ";

INSTANTIATE_TEST_SUITE_P(
    ContractionFlow, RefusedInput,
    ::testing::Values(
        BadInput{"throat particles that do not divide the wide width",
                 contraction_flow + "--set throat_particles=3,6 --set wide_width=14e-6",
                 {"'throat_particles'", "does not divide the channel width", "1.4e-05"}},
        BadInput{"a profile outside the period", contraction_flow + "--set profile_x=0,60e-6",
                 {"'profile_x'", "outside the period", "< 5e-05"}},
        BadInput{"a flux interval longer than the run", contraction_flow + "--set flux_interval=1e-3",
                 {"'flux_interval'", "end_time"}},
        BadInput{"one particle across the throat", contraction_flow + "--set throat_particles=1,5",
                 {"'throat_particles'", ">= 2"}},
        BadInput{"an unknown interpolation", contraction_flow + "--set interpolation=nearest",
                 {"'interpolation'", "moving_least_squares, shepard"}}),
    bad_input_name);

}  // namespace
