// SPDX-License-Identifier: GPL-3.0-or-later
// BVH: parsing, forward kinematics against hand-computed poses, channel order, the shared file.
#include "pxBvhFile.h"
#include "pxError.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace
{
std::string write(const std::string& name, const std::string& text)
{
  std::filesystem::create_directories(PARALLAX_TEST_OUTPUT_DIR);
  const std::string path = std::string(PARALLAX_TEST_OUTPUT_DIR) + "/mocap-" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

void expectPoint(const std::vector<double>& p, std::size_t joint, double x, double y, double z)
{
  EXPECT_NEAR(p[3 * joint], x, 1e-9) << "joint " << joint;
  EXPECT_NEAR(p[3 * joint + 1], y, 1e-9) << "joint " << joint;
  EXPECT_NEAR(p[3 * joint + 2], z, 1e-9) << "joint " << joint;
}

TEST(BvhFile, ForwardKinematicsMatchesHandComputedPoses)
{
  const std::string path = write("leg.bvh",
    "HIERARCHY\n"
    "ROOT Hips\n"
    "{\n"
    "  OFFSET 1 2 3\n"
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "  JOINT Knee\n"
    "  {\n"
    "    OFFSET 0 -10 0\n"
    "    CHANNELS 3 Xrotation Yrotation Zrotation\n"
    "    End Site\n"
    "    {\n"
    "      OFFSET 0 -5 0\n"
    "    }\n"
    "  }\n"
    "}\n"
    "MOTION\n"
    "Frames: 2\n"
    "Frame Time: 0.04\n"
    "0 0 0 0 0 0 0 0 0\n"
    "10 20 30 90 0 0 0 0 90\n");
  const parallax::BvhFile bvh = parallax::readBvh(path);
  ASSERT_EQ(bvh.Joints.size(), 3u);
  EXPECT_EQ(bvh.ChannelCount, 9u);
  EXPECT_EQ(bvh.Frames, 2u);
  EXPECT_DOUBLE_EQ(bvh.FrameTime, 0.04);
  EXPECT_EQ(bvh.Joints[1].Parent, 0);
  EXPECT_TRUE(bvh.Joints[2].EndSite);
  EXPECT_EQ(bvh.Joints[2].Name, "Knee_EndSite");
  const auto rest = bvh.jointPositions(0);
  expectPoint(rest, 0, 1, 2, 3);
  expectPoint(rest, 1, 1, -8, 3);
  expectPoint(rest, 2, 1, -13, 3);
  // Frame 2: root at offset + (10, 20, 30), turned 90 degrees about z; the knee turns another
  // 90 degrees about z, so the end site points up.
  const auto moved = bvh.jointPositions(1);
  expectPoint(moved, 0, 11, 22, 33);
  expectPoint(moved, 1, 21, 22, 33);
  expectPoint(moved, 2, 21, 27, 33);
  const parallax::MarkerTrial trial = bvh.jointTrial();
  EXPECT_DOUBLE_EQ(trial.Rate, 25.0);
  EXPECT_FLOAT_EQ(trial.position(1, 2)[1], 27.0f);
}

TEST(BvhFile, RotationOrderIsTheChannelOrder)
{
  auto endSite = [](const char* channels)
  {
    const std::string path = write(std::string("order-") + channels[0] + ".bvh",
      std::string("HIERARCHY\nROOT R\n{\n OFFSET 0 0 0\n CHANNELS 2 ") + channels +
        "\n End Site\n {\n  OFFSET 0 1 0\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.01\n90 90\n");
    return parallax::readBvh(path).jointPositions(0);
  };
  // R = Rz(90) Rx(90): (0,1,0) -> Rx -> (0,0,1) -> Rz -> (0,0,1).
  expectPoint(endSite("Zrotation Xrotation"), 1, 0, 0, 1);
  // R = Rx(90) Rz(90): (0,1,0) -> Rz -> (-1,0,0) -> Rx -> (-1,0,0).
  expectPoint(endSite("Xrotation Zrotation"), 1, -1, 0, 0);
}

TEST(BvhFile, SharedMixamoFileKeepsBoneLengths)
{
  const std::string path =
    std::string(PARALLAX_SHARED_DATA_DIR) + "/mocap/bvh-python/test_freebvh.bvh";
  if (!std::ifstream(path).good())
  {
    GTEST_SKIP() << "shared data file absent: " << path;
  }
  const parallax::BvhFile bvh = parallax::readBvh(path);
  std::size_t ends = 0;
  for (const auto& j : bvh.Joints)
  {
    ends += j.EndSite ? 1 : 0;
  }
  EXPECT_EQ(bvh.Joints.size() - ends, 55u);
  EXPECT_EQ(ends, 15u);
  EXPECT_EQ(bvh.ChannelCount, 168u);
  EXPECT_EQ(bvh.Frames, 69u);
  EXPECT_NEAR(1.0 / bvh.FrameTime, 30.0, 1e-3);
  EXPECT_EQ(bvh.Joints[0].Name, "mixamorig:Hips");
  const auto first = bvh.jointPositions(0);
  expectPoint(first, 0, -0.2399, 98.2948, -0.5224);
  // Rigid bones: every parent-child distance equals the length of the child's offset.
  for (std::size_t f = 0; f < bvh.Frames; f += 17)
  {
    const auto p = bvh.jointPositions(f);
    for (std::size_t j = 1; j < bvh.Joints.size(); ++j)
    {
      const auto parent = static_cast<std::size_t>(bvh.Joints[j].Parent);
      const auto& o = bvh.Joints[j].Offset;
      const double expected = std::sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]);
      const double dx = p[3 * j] - p[3 * parent];
      const double dy = p[3 * j + 1] - p[3 * parent + 1];
      const double dz = p[3 * j + 2] - p[3 * parent + 2];
      ASSERT_NEAR(std::sqrt(dx * dx + dy * dy + dz * dz), expected, 1e-9)
        << bvh.Joints[j].Name << " frame " << f;
    }
  }
}

TEST(BvhFile, BadFilesNameTheFileAndTheProblem)
{
  const std::string truncated = write("truncated.bvh",
    "HIERARCHY\nROOT R\n{\n OFFSET 0 0 0\n CHANNELS 1 Xrotation\n}\nMOTION\nFrames: 3\n"
    "Frame Time: 0.01\n1\n2\n");
  try
  {
    parallax::readBvh(truncated);
    FAIL() << "accepted";
  }
  catch (const parallax::Error& e)
  {
    EXPECT_EQ(e.subject(), truncated);
    EXPECT_NE(e.reason().find("truncated"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parallax::readBvh(write("channel.bvh",
                 "HIERARCHY\nROOT R\n{\n OFFSET 0 0 0\n CHANNELS 1 Wrotation\n}\nMOTION\n")),
    parallax::Error);
  EXPECT_THROW(
    parallax::readBvh(write("open.bvh", "HIERARCHY\nROOT R\n{\n OFFSET 0 0 0\n")), parallax::Error);
  EXPECT_THROW(parallax::readBvh(write("empty.bvh", "")), parallax::Error);
}
} // namespace
