// A study vessel's water depth (docs/formats/study.md, `water_depth_m`): read for a vessel folder,
// passed to the panel method, and refused where it cannot apply (strip theory's deep-water
// sections, a database that brings its own depth, a berthed vessel that lies in its berth's).
#include <gtest/gtest.h>

#include <string>

#include <fmt/format.h>

#include "core/error.hpp"
#include "study/run_study.hpp"
#include "study/vessel_responses.hpp"
#include "test_support.hpp"

using namespace workability;

namespace {
std::string study_with(const std::string& vessel) {
  return fmt::format(
      "name = 'depth'\ncriteria = '{0}/criteria/marin-dsv.toml'\nheadings_deg = [180]\n"
      "[[vessel]]\nname = 'v'\n{1}\n"
      "[job]\nclimate = '{0}/climates/northsea-marin1986'\nhours = 12\npenalty = 'none'\nmethod = 'exact'\n",
      test::source_dir().string(), vessel);
}
std::string message_of(const std::string& file) {
  try {
    (void)study::read_study(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(StudyWaterDepth, IsReadForAVesselFolderAndRefusedWhereItCannotApply) {
  const auto dir = test::temporary_folder("study_water_depth");
  const std::string src = test::source_dir().string();
  const auto ok = test::write_file(dir / "ok.toml", study_with("folder = '" + src + "/vessels/box-barge-100x20x5'\nwater_depth_m = 12.5"));
  const auto spec = study::read_study(ok.string());
  ASSERT_EQ(spec.vessels.size(), 1u);
  ASSERT_TRUE(spec.vessels[0].water_depth_m.has_value());
  EXPECT_DOUBLE_EQ(*spec.vessels[0].water_depth_m, 12.5);
  EXPECT_NE(spec.vessels[0].water_depth_source.find("water_depth_m"), std::string::npos);

  const auto negative = test::write_file(dir / "neg.toml", study_with("folder = '" + src + "/vessels/box-barge-100x20x5'\nwater_depth_m = -3"));
  EXPECT_NE(message_of(negative.string()).find("must be a positive depth"), std::string::npos);
  const auto wamit = test::write_file(dir / "wamit.toml", study_with("wamit = '" + src + "/x'\nwater_depth_m = 12"));
  EXPECT_NE(message_of(wamit.string()).find("brings its own depth"), std::string::npos);

  // Strip theory (the DSV's method) has deep-water sections: refused before any computation.
  const auto strip = test::write_file(dir / "strip.toml", study_with("folder = '" + src + "/vessels/dsv-80'\nwater_depth_m = 15"));
  const auto strip_spec = study::read_study(strip.string());
  try {
    (void)study::vessel_responses(strip_spec.vessels[0], {3.14159}, false);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("needs the panel method"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("strip.toml"), std::string::npos) << e.what();
  }
}
