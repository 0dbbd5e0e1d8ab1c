#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "studies/harness/input_error.h"
#include "studies/harness/parameters.h"
#include "studies/harness/study.h"

namespace {

studies::ParameterSet example() {
  studies::ParameterSet p;
  p.declare_real("viscosity", "1e-6", "m^2/s", "kinematic viscosity", 0.0, false);
  p.declare_integer("rows", "3", "wall rows", 1, 10);
  p.declare_integer_list("resolutions", "10,20", "particles across", 4, 1000);
  p.declare_real_list("times", "0.1,1", "s", "comparison times", 0.0, false);
  p.declare_choice("kernel", "quintic_spline", "kernel", {"cubic_spline", "quintic_spline"});
  p.declare_flag("snapshots", true, "write snapshots");
  return p;
}

// The message of the InputError that `f` throws.
template <class F>
std::string refusal(F&& f) {
  try {
    f();
  } catch (const studies::InputError& e) {
    return e.what();
  }
  return "(not refused)";
}

TEST(ParameterSet, ReadsDefaultsAndOverrides) {
  auto p = example();
  EXPECT_DOUBLE_EQ(p.real("viscosity"), 1e-6);
  EXPECT_EQ(p.integer_list("resolutions"), (std::vector<long>{10, 20}));
  p.set_assignment("resolutions=10, 20,40");
  p.set("kernel", "cubic_spline");
  p.set("snapshots", "false");
  EXPECT_EQ(p.integer_list("resolutions"), (std::vector<long>{10, 20, 40}));
  EXPECT_EQ(p.choice("kernel"), "cubic_spline");
  EXPECT_FALSE(p.flag("snapshots"));
  EXPECT_EQ(p.real_list("times"), (std::vector<double>{0.1, 1.0}));
}

TEST(ParameterSet, RefusesBadValuesNamingParameterValueAndAllowedRange) {
  auto p = example();
  const std::string negative = refusal([&] { p.set("viscosity", "-1e-6"); });
  EXPECT_NE(negative.find("'viscosity'"), std::string::npos) << negative;
  EXPECT_NE(negative.find("-1e-6"), std::string::npos) << negative;
  EXPECT_NE(negative.find("> 0"), std::string::npos) << negative;
  EXPECT_NE(refusal([&] { p.set("viscosity", "0"); }).find("out of range"), std::string::npos);
  EXPECT_NE(refusal([&] { p.set("viscosity", "1e-6x"); }).find("not a number"), std::string::npos);
  EXPECT_NE(refusal([&] { p.set("viscosity", "nan"); }).find("not a number"), std::string::npos);
  EXPECT_NE(refusal([&] { p.set("rows", "2.5"); }).find("not a whole number"), std::string::npos);
  EXPECT_NE(refusal([&] { p.set("resolutions", "10,2"); }).find("out of range"), std::string::npos);
  EXPECT_NE(refusal([&] { p.set("resolutions", "20,10"); }).find("increasing"), std::string::npos);
  EXPECT_NE(refusal([&] { p.set("resolutions", "10,,20"); }).find("not a whole number"), std::string::npos);
  EXPECT_NE(refusal([&] { p.set("times", ""); }).find("empty"), std::string::npos);
  EXPECT_NE(refusal([&] { p.set("kernel", "gauss"); }).find("one of cubic_spline, quintic_spline"),
            std::string::npos);
  const std::string unknown = refusal([&] { p.set("viscosty", "1"); });
  EXPECT_NE(unknown.find("unknown parameter 'viscosty'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("viscosity"), std::string::npos) << unknown;  // lists the known ones
  EXPECT_NE(refusal([&] { p.set_assignment("viscosity"); }).find("name=value"), std::string::npos);
  // A refused value leaves the parameter as it was.
  EXPECT_DOUBLE_EQ(p.real("viscosity"), 1e-6);
}

TEST(ParameterSet, ReadsAParameterFileAndRefusesMalformedLines) {
  const std::string path = ::testing::TempDir() + "/example.prm";
  {
    std::ofstream out(path);
    out << "# a comment\nset viscosity = 2e-6   # trailing comment\n\nset rows = 4\n";
  }
  auto p = example();
  p.read_prm(path);
  EXPECT_DOUBLE_EQ(p.real("viscosity"), 2e-6);
  EXPECT_EQ(p.integer("rows"), 4);
  {
    std::ofstream out(path);
    out << "viscosity 2e-6\n";
  }
  EXPECT_NE(refusal([&] { p.read_prm(path); }).find(":1: expected 'set name = value'"), std::string::npos);
  EXPECT_NE(refusal([&] { p.read_prm(path + ".missing"); }).find("cannot be read"), std::string::npos);
  std::remove(path.c_str());
}

}  // namespace

// Every study ships a parameter file (studies/prm/STUDY.prm, from `rbc-study params STUDY --prm`):
// it must be accepted by its study and give the embedded defaults.
TEST(ShippedParameterFiles, EveryStudyReadsItsOwnFileBackToItsDefaults) {
  for (const auto& study : studies::all_studies()) {
    studies::ParameterSet defaults, from_file;
    study->declare_parameters(defaults, false);
    study->declare_parameters(from_file, false);
    const std::string path = std::string(RBC_SOURCE_DIR) + "/studies/prm/" + study->name() + ".prm";
    ASSERT_NO_THROW(from_file.read_prm(path)) << path;
    ASSERT_EQ(defaults.all().size(), from_file.all().size());
    for (std::size_t k = 0; k < defaults.all().size(); ++k) {
      EXPECT_EQ(defaults.all()[k].value, from_file.all()[k].value) << study->name() << ": " << defaults.all()[k].name;
      EXPECT_TRUE(from_file.all()[k].given) << study->name() << ": " << defaults.all()[k].name << " not in the file";
    }
  }
}
