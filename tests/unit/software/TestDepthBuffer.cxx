// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 6: the z-buffer (seed II.8): word length, quantisation and the tie rule.
#include "pxDepthBuffer.h"
#include "pxError.h"
#include "pxSoftwareRenderer.h"
#include "pxSoftwareTestSupport.h"

#include <gtest/gtest.h>

using namespace parallax;

TEST(DepthBuffer, QuantisesToTwoToTheBitsLevels)
{
  for (int bits : { 16, 24, 32 })
  {
    const std::uint64_t top = (std::uint64_t{ 1 } << bits) - 1;
    EXPECT_EQ(DepthBuffer::farValue(bits), top);
    EXPECT_EQ(DepthBuffer::quantize(0.0, bits), 0u);
    EXPECT_EQ(DepthBuffer::quantize(1.0, bits), top);
    EXPECT_EQ(DepthBuffer::quantize(-0.5, bits), 0u); // clamped
    EXPECT_EQ(DepthBuffer::quantize(7.0, bits), top); // clamped
    // One level is 1 / (2^b - 1); half a level rounds to the nearest.
    const double level = 1.0 / double(top);
    EXPECT_EQ(DepthBuffer::quantize(0.25 + 0.4 * level, bits), DepthBuffer::quantize(0.25, bits));
    EXPECT_EQ(
      DepthBuffer::quantize(0.25 + 1.0 * level, bits), DepthBuffer::quantize(0.25, bits) + 1);
  }
  EXPECT_EQ(DepthBuffer::quantize(0.5, 16), 32768u); // 32767.5 -> nearest (even)
  EXPECT_EQ(DepthBuffer::quantize(0.5, 24), 8388608u);
  EXPECT_THROW(DepthBuffer(4, 4, 0), Error);
  EXPECT_THROW(DepthBuffer(4, 4, 33), Error);
}

TEST(DepthBuffer, TiesKeepTheFirstFragment)
{
  DepthBuffer z(2, 1, 24);
  EXPECT_EQ(z.at(0, 0), DepthBuffer::farValue(24));
  EXPECT_TRUE(z.testAndSet(0, 0, 1000));
  EXPECT_FALSE(z.testAndSet(0, 0, 1000)); // equal: the first one stays
  EXPECT_FALSE(z.testAndSet(0, 0, 1001)); // farther
  EXPECT_TRUE(z.testAndSet(0, 0, 999));   // strictly nearer
  EXPECT_EQ(z.at(0, 0), 999u);
  EXPECT_FALSE(z.testAndSet(1, 1 - 1, DepthBuffer::farValue(24))); // the far plane itself
}

TEST(DepthBuffer, SixteenBitsMergeWhatTwentyFourBitsSeparate)
{
  // Two window depths 1e-6 apart: less than a 16-bit level (1.5e-5), more than a 24-bit one
  // (6e-8).
  const double a = 0.6, b = 0.6 + 1e-6;
  EXPECT_EQ(DepthBuffer::quantize(a, 16), DepthBuffer::quantize(b, 16));
  EXPECT_LT(DepthBuffer::quantize(a, 24), DepthBuffer::quantize(b, 24));
  EXPECT_LT(DepthBuffer::quantize(a, 32), DepthBuffer::quantize(b, 32));
}

TEST(DepthBuffer, NearlyCoplanarSquaresShowTheTieRuleInTheImage)
{
  // Red square drawn first, green square drawn second and slightly NEARER (by less than one
  // 16-bit level, more than one 24-bit level, in window depth). 24 bits: green wins (nearer).
  // 16 bits: the depths tie and the first drawn, red, stays.
  auto square = [](double z, const std::array<double, 3>& color)
  {
    SoftwareMesh m;
    m.Surface = ProceduralSources::create("plane", { { "size", { 1.0, 1.0 } } });
    m.World = Transform::translation({ 0, 0, z });
    m.Look.Color = color;
    m.Look.Specular = 0;
    return m;
  };
  // View from z = 2 towards the origin, near 1, far 3: window depth d(z_eye) changes by
  // about 1.7e-6 per 1e-6 of eye depth near z_eye = -2 (dd/dz = f n / ((f - n) z^2) * 2 / 2).
  const SoftwareCamera cam = test::lookAtCamera({ 0, 0, 2 }, { 0, 0, 0 }, 30, 64, 64, 1, 3);
  const std::vector<SoftwareMesh> scene = { square(0.0, { 1, 0, 0 }), square(4e-6, { 0, 1, 0 }) };
  SoftwareOptions o;
  o.Lights = { SoftwareLight::headlight(1.0) };
  o.DepthBits = 24;
  const SoftwareFrame f24 = SoftwareRenderer::render(scene, cam, o);
  o.DepthBits = 16;
  const SoftwareFrame f16 = SoftwareRenderer::render(scene, cam, o);
  const auto c24 = test::pixel(f24.Image, 32, 32);
  const auto c16 = test::pixel(f16.Image, 32, 32);
  EXPECT_GT(c24[1], 200);
  EXPECT_EQ(c24[0], 0);
  EXPECT_GT(c16[0], 200);
  EXPECT_EQ(c16[1], 0);
}
