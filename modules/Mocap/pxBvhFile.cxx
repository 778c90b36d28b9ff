// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxBvhFile.h"

#include "pxError.h"
#include "pxMappedFile.h"
#include "pxMocapText.h"

#include <cmath>

namespace parallax
{
namespace
{
using namespace mocaptext;

using Matrix = std::array<double, 16>;

Matrix identity()
{
  return { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
}

Matrix multiply(const Matrix& a, const Matrix& b)
{
  Matrix c{};
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      double s = 0.0;
      for (int k = 0; k < 4; ++k)
      {
        s += a[i * 4 + k] * b[k * 4 + j];
      }
      c[i * 4 + j] = s;
    }
  }
  return c;
}

Matrix rotation(int axis, double degrees)
{
  const double r = degrees * M_PI / 180.0;
  const double c = std::cos(r);
  const double s = std::sin(r);
  Matrix m = identity();
  const int i = (axis + 1) % 3;
  const int j = (axis + 2) % 3;
  m[i * 4 + i] = c;
  m[i * 4 + j] = -s;
  m[j * 4 + i] = s;
  m[j * 4 + j] = c;
  return m;
}

/** Tokens with their line numbers. */
struct Tokens
{
  std::vector<std::string_view> Text;
  std::vector<std::size_t> Line;
  std::size_t Next = 0;
};
} // namespace

std::vector<std::array<double, 16>> BvhFile::worldTransforms(std::size_t frame) const
{
  std::vector<Matrix> world(this->Joints.size());
  const double* row = frame < this->Frames ? &this->Motion[frame * this->ChannelCount] : nullptr;
  for (std::size_t j = 0; j < this->Joints.size(); ++j)
  {
    const BvhJoint& joint = this->Joints[j];
    double t[3] = { joint.Offset[0], joint.Offset[1], joint.Offset[2] };
    Matrix r = identity();
    for (std::size_t c = 0; c < joint.Channels.size(); ++c)
    {
      const double v = row ? row[joint.FirstChannel + c] : 0.0;
      const int ch = static_cast<int>(joint.Channels[c]);
      if (ch < 3)
      {
        t[ch] += v;
      }
      else
      {
        r = multiply(r, rotation(ch - 3, v));
      }
    }
    Matrix local = r;
    local[3] = t[0];
    local[7] = t[1];
    local[11] = t[2];
    world[j] =
      joint.Parent < 0 ? local : multiply(world[static_cast<std::size_t>(joint.Parent)], local);
  }
  return world;
}

std::vector<double> BvhFile::jointPositions(std::size_t frame) const
{
  const auto world = this->worldTransforms(frame);
  std::vector<double> out(world.size() * 3);
  for (std::size_t j = 0; j < world.size(); ++j)
  {
    out[3 * j] = world[j][3];
    out[3 * j + 1] = world[j][7];
    out[3 * j + 2] = world[j][11];
  }
  return out;
}

MarkerTrial BvhFile::jointTrial() const
{
  MarkerTrial trial;
  for (const auto& j : this->Joints)
  {
    trial.Labels.push_back(j.Name);
  }
  trial.Units = "";
  trial.Rate = this->FrameTime > 0.0 ? 1.0 / this->FrameTime : 0.0;
  trial.FirstFrame = 1;
  trial.resize(this->Frames, this->Joints.size());
  trial.Residuals.assign(this->Frames * this->Joints.size(), 0.0f);
  for (std::size_t f = 0; f < this->Frames; ++f)
  {
    const auto p = this->jointPositions(f);
    for (std::size_t k = 0; k < p.size(); ++k)
    {
      trial.Positions[f * p.size() + k] = static_cast<float>(p[k]);
    }
  }
  return trial;
}

BvhFile readBvh(const std::string& path)
{
  MappedFile map(path);
  if (map.size() == 0)
  {
    throw Error(path, "file is empty");
  }
  const std::string_view text(reinterpret_cast<const char*>(map.data()), map.size());
  Tokens tokens;
  {
    const auto all = lines(text);
    for (std::size_t l = 0; l < all.size(); ++l)
    {
      for (auto w : words(all[l]))
      {
        tokens.Text.push_back(w);
        tokens.Line.push_back(l + 1);
      }
    }
  }
  auto where = [&]() -> std::string
  {
    const std::size_t i = tokens.Next < tokens.Line.size() ? tokens.Next : tokens.Line.size() - 1;
    return tokens.Line.empty() ? std::string("end of file")
                               : "line " + std::to_string(tokens.Line[i]);
  };
  auto next = [&](const char* expected) -> std::string_view
  {
    if (tokens.Next >= tokens.Text.size())
    {
      throw Error(path, std::string("truncated: expected ") + expected + " at the end of the file");
    }
    return tokens.Text[tokens.Next++];
  };
  auto expect = [&](std::string_view word)
  {
    const std::string w = where();
    const std::string_view t = next(std::string(word).c_str());
    if (t != word)
    {
      throw Error(
        path, w + ": expected '" + std::string(word) + "', found '" + std::string(t) + "'");
    }
  };
  auto number = [&](const char* what) -> double
  {
    const std::string w = where();
    const std::string_view t = next(what);
    double v = 0.0;
    if (!parse(t, v))
    {
      throw Error(path, w + ": " + what + " '" + std::string(t) + "' is not a number");
    }
    return v;
  };

  BvhFile bvh;
  expect("HIERARCHY");
  std::vector<int> stack;
  auto readOffset = [&](BvhJoint& joint)
  {
    expect("OFFSET");
    for (int k = 0; k < 3; ++k)
    {
      joint.Offset[static_cast<std::size_t>(k)] = number("OFFSET value");
    }
  };
  while (tokens.Next < tokens.Text.size() && tokens.Text[tokens.Next] != "MOTION")
  {
    const std::string w = where();
    const std::string_view t = next("ROOT");
    if (t == "ROOT" || t == "JOINT")
    {
      if (t == "JOINT" && stack.empty())
      {
        throw Error(path, w + ": JOINT outside a ROOT");
      }
      BvhJoint joint;
      joint.Name = std::string(next("a joint name"));
      joint.Parent = stack.empty() ? -1 : stack.back();
      expect("{");
      readOffset(joint);
      const std::string cw = where();
      expect("CHANNELS");
      const double n = number("channel count");
      if (n < 0 || n > 6 || n != std::floor(n))
      {
        throw Error(path, cw + ": bad channel count " + std::to_string(n));
      }
      joint.FirstChannel = bvh.ChannelCount;
      for (int c = 0; c < static_cast<int>(n); ++c)
      {
        const std::string chw = where();
        const std::string_view name = next("a channel name");
        static const char* names[] = {
          "Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"
        };
        int found = -1;
        for (int k = 0; k < 6; ++k)
        {
          if (name == names[k])
          {
            found = k;
          }
        }
        if (found < 0)
        {
          throw Error(path, chw + ": unknown channel '" + std::string(name) + "'");
        }
        joint.Channels.push_back(static_cast<BvhChannel>(found));
      }
      bvh.ChannelCount += joint.Channels.size();
      bvh.Joints.push_back(std::move(joint));
      stack.push_back(static_cast<int>(bvh.Joints.size() - 1));
    }
    else if (t == "End")
    {
      if (stack.empty())
      {
        throw Error(path, w + ": End Site outside a joint");
      }
      expect("Site");
      BvhJoint end;
      end.Parent = stack.back();
      end.Name = bvh.Joints[static_cast<std::size_t>(stack.back())].Name + "_EndSite";
      end.EndSite = true;
      end.FirstChannel = bvh.ChannelCount;
      expect("{");
      readOffset(end);
      expect("}");
      bvh.Joints.push_back(std::move(end));
    }
    else if (t == "}")
    {
      if (stack.empty())
      {
        throw Error(path, w + ": unbalanced '}'");
      }
      stack.pop_back();
    }
    else
    {
      throw Error(path, w + ": unexpected '" + std::string(t) + "' in the HIERARCHY");
    }
  }
  if (!stack.empty())
  {
    throw Error(path, "truncated: the HIERARCHY is not closed (missing '}')");
  }
  if (bvh.Joints.empty())
  {
    throw Error(path, "the HIERARCHY has no ROOT");
  }
  expect("MOTION");
  expect("Frames:");
  const double frames = number("frame count");
  if (frames < 0 || frames != std::floor(frames))
  {
    throw Error(path, "bad frame count " + std::to_string(frames));
  }
  expect("Frame");
  expect("Time:");
  bvh.FrameTime = number("frame time");
  if (!(bvh.FrameTime > 0.0))
  {
    throw Error(path, "Frame Time must be positive");
  }
  bvh.Frames = static_cast<std::size_t>(frames);
  const std::size_t values = bvh.Frames * bvh.ChannelCount;
  const std::size_t available = tokens.Text.size() - tokens.Next;
  if (available < values)
  {
    throw Error(path,
      "truncated: MOTION declares " + std::to_string(bvh.Frames) + " frames of " +
        std::to_string(bvh.ChannelCount) + " channels but holds " + std::to_string(available) +
        " of " + std::to_string(values) + " values");
  }
  bvh.Motion.resize(values);
  for (std::size_t i = 0; i < values; ++i)
  {
    bvh.Motion[i] = number("motion value");
  }
  return bvh;
}
} // namespace parallax
