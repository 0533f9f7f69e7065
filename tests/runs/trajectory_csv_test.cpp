#include "runs/trajectory_csv.h"

#include <gtest/gtest.h>

#include <sstream>

namespace adam::runs {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

// two modules (four cubes), the second one's hinge sampled, two frames
sim::Trajectory two_frames() {
  sim::Trajectory t;
  t.fps = 40;
  t.settle = 1;
  t.dt = 0.005;
  t.total_mass = 0.4;
  t.modules = {"body", "body.leg"};
  t.hinge_modules = {1};
  for (int k = 0; k < 2; ++k) {
    sim::TrajectoryFrame f;
    f.time = k * 0.025;
    f.com = core::Vec3(0.1 * k, 0, 0.03);
    f.cubes.assign(4, core::Pose{core::Mat3::Identity(), core::Vec3(0.5, 0.25, 0.03)});
    f.hinges = {{12.5 * k, 30, -45, 0.125, 0.0625 * k}};
    if (k == 1) f.ground_contacts = {0, 2};
    f.penetration = 0.0001 * k;
    t.frames.push_back(f);
  }
  return t;
}

TEST(TrajectoryCsv, CommentsThenAHeaderThenAFrameARow) {
  const auto lines = lines_of(trajectory_csv(two_frames()));
  ASSERT_EQ(lines.size(), 6u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(lines[static_cast<std::size_t>(i)].rfind("# ", 0), 0u) << lines[static_cast<std::size_t>(i)];
  EXPECT_NE(lines[0].find("40 frames per second, physics step 0.005 s"), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find("0=body 1=body.leg"), std::string::npos) << lines[1];
  EXPECT_NE(lines[2].find("*_torque N m"), std::string::npos) << lines[2];
  const auto header = fields_of(lines[3]);
  ASSERT_EQ(header.size(), 4u + 4 * 7 + 5 + 4 + 1);
  EXPECT_EQ(header[0], "time");
  EXPECT_EQ(header[4], "cube0_x");
  EXPECT_EQ(header[31], "cube3_qz");
  EXPECT_EQ((std::vector<std::string>(header.begin() + 32, header.begin() + 37)),
            (std::vector<std::string>{"body.leg_angle", "body.leg_target", "body.leg_rate", "body.leg_torque",
                                      "body.leg_work"}));
  EXPECT_EQ((std::vector<std::string>(header.begin() + 37, header.end())),
            (std::vector<std::string>{"cube0_contact", "cube1_contact", "cube2_contact", "cube3_contact",
                                      "penetration"}));
  const auto row = fields_of(lines[5]);
  ASSERT_EQ(row.size(), header.size());
  EXPECT_EQ(row[0], "0.025");
  EXPECT_EQ(row[1], "0.1");
  EXPECT_EQ(row[4], "0.5");
  EXPECT_EQ(row[7], "1");  // qw of the identity
  EXPECT_EQ((std::vector<std::string>(row.begin() + 32, row.end())),
            (std::vector<std::string>{"12.5", "30", "-45", "0.125", "0.0625", "1", "0", "1", "0", "0.0001"}));
  const auto first = fields_of(lines[4]);
  EXPECT_EQ((std::vector<std::string>(first.begin() + 37, first.end())),
            (std::vector<std::string>{"0", "0", "0", "0", "0"}));
}

TEST(TrajectoryCsv, WithoutPathsOrSamplesTheModulesAreNumberedAndTheFieldsEmpty) {
  sim::Trajectory t = two_frames();
  t.modules.clear();
  t.frames[0].hinges.clear();
  const auto lines = lines_of(trajectory_csv(t));
  EXPECT_NE(lines[1].find("0=m0 1=m1"), std::string::npos) << lines[1];
  EXPECT_NE(lines[3].find(",m1_angle,m1_target,m1_rate,m1_torque,m1_work,"), std::string::npos) << lines[3];
  const auto first = fields_of(lines[4]);
  ASSERT_EQ(first.size(), fields_of(lines[3]).size());
  for (std::size_t i = 32; i < 37; ++i) EXPECT_EQ(first[i], "");
}

TEST(TrajectoryCsv, NumbersAreExact) {
  sim::Trajectory t = two_frames();
  t.frames[1].com.x() = 0.1 + 0.2;
  const auto lines = lines_of(trajectory_csv(t));
  EXPECT_EQ(fields_of(lines[5])[1], "0.30000000000000004");
  EXPECT_EQ(trajectory_csv(t), trajectory_csv(t));
}

}  // namespace
}  // namespace adam::runs
