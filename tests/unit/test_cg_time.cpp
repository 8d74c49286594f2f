// The time side of coarse-graining (CgAccumulator): the temporal smoothing kernel of mode smoothed, windows of
// mode average, and a checkpoint taken between samples. Fields averaged over the whole box (no resolved
// direction), where the kernel is 1/V and every field has a closed form: the momentum density is sum m v / V.
// Reference values are computed here from the definitions; each tolerance says where it comes from.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "cg/cg_accumulator.hpp"
#include "cg/cg_settings.hpp"
#include "cg/cg_snapshot.hpp"
#include "io/binary_stream.hpp"

using namespace dpm;

namespace {

const Box kBox{Vec3(0, 0, 0), Vec3(0.2, 0.1, 0.4)};
constexpr double kVolume = 0.2 * 0.1 * 0.4;
constexpr double kMass = 2e-3;

// One particle at rest in the box's middle with a velocity v(t) along x: the averaged momentum density is
// kMass v(t) / kVolume.
CgSnapshot sampleAt(double t, double vx) {
  CgSnapshot s;
  s.time = t;
  s.species = {0};
  s.radius = {0.01};
  s.mass = {kMass};
  s.position = {Vec3(0.1, 0.05, 0.2)};
  s.velocity = {Vec3(vx, 0, 0)};
  s.held = {0};
  return s;
}

CgSettings settingsFor(CgTimeMode mode) {
  CgSettings s;
  s.kernel = CgKernelType::Gaussian;
  s.width = 1;  // what readCgSettings sets with no resolved direction
  s.bounds = kBox, s.domain = kBox;
  s.hasSpecies = {1};
  s.speciesNames = {"grain"};
  s.fields = {"momentum"};
  s.mode = mode;
  s.start = 0, s.end = 1;
  return s;
}

CgSettings smoothed(double timeWidth, double frameInterval) {
  CgSettings s = settingsFor(CgTimeMode::Smoothed);
  s.timeWidth = timeWidth, s.frameInterval = frameInterval, s.timeCutoffInWidths = 3;
  return s;
}

double momentumX(const CgFrame& f) { return f.fields.at(0).values.at(0); }

// Samples every dt from 0 to `end` (inclusive) of v(t), through the accumulator; all frames, in order.
template <class Velocity>
std::vector<CgFrame> run(CgAccumulator& acc, double dt, int samples, Velocity v) {
  std::vector<CgFrame> frames;
  for (int n = 0; n < samples; ++n)
    for (auto& f : acc.add(sampleAt(n * dt, v(n * dt)))) frames.push_back(std::move(f));
  for (auto& f : acc.finish()) frames.push_back(std::move(f));
  return frames;
}

}  // namespace

// A symmetric temporal kernel on samples placed symmetrically about a frame's time reproduces a velocity that
// is linear in time exactly: the weighted mean of a + b t_s is a + b t_k when the weights are even about t_k.
// Frames every 0.05 s with samples every 0.005 s and a reach of 3 x 0.021 s (no sample exactly at the reach):
// the frames from t = 0.1 to 0.9 have their whole support inside the sampled span [0, 1]. Tolerance: 1e-12
// relative (sums of 25 terms).
TEST(CgSmoothed, ReproducesAVelocityLinearInTimeWhereItsSupportIsSampled) {
  CgAccumulator acc(smoothed(0.021, 0.05));
  auto v = [](double t) { return 0.3 - 1.7 * t; };
  const auto frames = run(acc, 0.005, 201, v);
  ASSERT_EQ(frames.size(), 21u);  // t_k = 0, 0.05, ..., 1
  int inside = 0;
  for (const CgFrame& f : frames) {
    EXPECT_NEAR(f.time, 0.05 * static_cast<double>(f.number), 1e-15);
    if (f.time < 0.063 || f.time > 0.937) continue;
    ++inside;
    const double want = kMass * v(f.time) / kVolume;
    EXPECT_NEAR(momentumX(f), want, 1e-12 * std::abs(want) + 1e-15) << "frame at t = " << f.time;
    EXPECT_EQ(f.samples, 25u);  // |t_s - t_k| < 0.063: 12 samples either side and the one at t_k
  }
  EXPECT_EQ(inside, 17);
}

// The weights are renormalised over the samples a frame has, so a constant stays constant at the ends of the
// span too (where the support is one-sided), and a quadratic is biased towards its interior there. Tolerance
// 1e-13 relative (round-off in the weights' sum).
TEST(CgSmoothed, KeepsAConstantExactAtTheEnds) {
  CgAccumulator acc(smoothed(0.021, 0.05));
  const auto frames = run(acc, 0.005, 201, [](double) { return 0.8; });
  ASSERT_EQ(frames.size(), 21u);
  for (const CgFrame& f : frames) EXPECT_NEAR(momentumX(f), kMass * 0.8 / kVolume, 1e-13 * kMass * 0.8 / kVolume);
  EXPECT_EQ(frames.front().samples, 13u);  // t_s in [0, 0.063): one-sided
  EXPECT_DOUBLE_EQ(frames.front().firstTime, 0.0);
}

// Against the definition: frame k is sum_s w_s m v_s / (V sum_s w_s) with w_s = exp(-(t_s - t_k)^2 / 2 tau^2)
// over |t_s - t_k| < 3 tau, here for v = sin(7 t) and frames every 0.03 s on samples every 0.004 s (frame times
// fall between samples). Tolerance 1e-12 relative (both sides sum the same ~40 terms in another order).
TEST(CgSmoothed, IsTheGaussianWeightedMeanOfTheSamples) {
  const double tau = 0.025, dt = 0.004;
  CgAccumulator acc(smoothed(tau, 0.03));
  auto v = [](double t) { return std::sin(7 * t); };
  const auto frames = run(acc, dt, 251, v);
  ASSERT_EQ(frames.size(), 34u);  // t_k = 0 ... 0.99
  for (const CgFrame& f : frames) {
    double weights = 0, weighted = 0;
    for (int n = 0; n < 251; ++n) {
      const double t = n * dt, u = (t - f.time) / tau;
      if (std::abs(t - f.time) >= 3 * tau) continue;
      weights += std::exp(-0.5 * u * u);
      weighted += std::exp(-0.5 * u * u) * kMass * v(t) / kVolume;
    }
    EXPECT_NEAR(momentumX(f), weighted / weights, 1e-12 * kMass / kVolume) << "frame at t = " << f.time;
  }
}

// A frame is written once no later sample can reach it: with the first sample beyond t_k + 3 tau, not before.
TEST(CgSmoothed, WritesEachFrameAsSoonAsItIsComplete) {
  CgAccumulator acc(smoothed(0.021, 0.05));
  std::vector<double> written;  // the sample time at which each frame came out
  for (int n = 0; n <= 200; ++n)
    for (auto& f : acc.add(sampleAt(n * 0.005, 1.0))) {
      EXPECT_GT(n * 0.005, f.time + 0.063);
      EXPECT_LT(n * 0.005, f.time + 0.063 + 0.005);
      written.push_back(f.time);
    }
  EXPECT_EQ(written.size(), 19u);  // frames up to t = 0.9; the last two wait for finish()
  EXPECT_EQ(acc.finish().size(), 2u);
}

// A checkpoint between samples (several frames open, partly summed) resumes to the same frames, bit for bit.
TEST(CgSmoothed, ResumesFromItsSavedStateBitForBit) {
  auto v = [](double t) { return std::cos(3 * t); };
  CgAccumulator whole(smoothed(0.02, 0.01));
  const auto reference = run(whole, 0.005, 201, v);

  CgAccumulator first(smoothed(0.02, 0.01));
  std::vector<CgFrame> frames;
  for (int n = 0; n < 97; ++n)
    for (auto& f : first.add(sampleAt(n * 0.005, v(n * 0.005)))) frames.push_back(std::move(f));
  BinaryWriter out;
  first.saveState(out);
  CgAccumulator second(smoothed(0.02, 0.01));
  BinaryReader in(out.bytes(), "test state");
  second.restoreState(in);
  for (int n = 97; n <= 200; ++n)
    for (auto& f : second.add(sampleAt(n * 0.005, v(n * 0.005)))) frames.push_back(std::move(f));
  for (auto& f : second.finish()) frames.push_back(std::move(f));

  ASSERT_EQ(frames.size(), reference.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    EXPECT_EQ(frames[k].number, reference[k].number);
    EXPECT_EQ(frames[k].samples, reference[k].samples);
    EXPECT_EQ(momentumX(frames[k]), momentumX(reference[k])) << "frame " << k;
  }
}

// Mode average with a window: each frame is the plain mean of its window's samples (windows of 0.1 s on
// samples every 0.025 s: four per window, the sample at a window's start belonging to it; the sample at the
// end, t = 1, closes the last window instead of opening an eleventh).
TEST(CgAverage, EachWindowIsTheMeanOfItsSamples) {
  CgSettings s = settingsFor(CgTimeMode::Average);
  s.window = 0.1;
  CgAccumulator acc(s);
  auto v = [](double t) { return t * t; };
  const auto frames = run(acc, 0.025, 41, v);
  ASSERT_EQ(frames.size(), 10u);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const int samples = k + 1 < frames.size() ? 4 : 5;
    double mean = 0;
    for (int n = 0; n < samples; ++n) mean += v(0.1 * static_cast<double>(k) + 0.025 * n) / samples;
    EXPECT_EQ(frames[k].samples, static_cast<std::uint64_t>(samples));
    EXPECT_NEAR(momentumX(frames[k]), kMass * mean / kVolume, 1e-12 * kMass / kVolume);
    EXPECT_NEAR(frames[k].time, 0.1 * static_cast<double>(k) + 0.0125 * (samples - 1), 1e-12);
  }
}

// With no 'end' the run's end time closes the last window the same way (the run's last state may lie a fraction
// of a step past it).
TEST(CgAverage, TheRunsLastStateClosesTheLastWindow) {
  CgSettings s = settingsFor(CgTimeMode::Average);
  s.window = 0.5;
  s.end = std::numeric_limits<double>::infinity();
  s.runEnd = 1.0;
  CgAccumulator acc(s);
  std::vector<CgFrame> frames;
  for (double t : {0.0, 0.25, 0.5, 0.75, 1.0 + 1e-12})
    for (auto& f : acc.add(sampleAt(t, 1.0))) frames.push_back(std::move(f));
  for (auto& f : acc.finish()) frames.push_back(std::move(f));
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[1].samples, 3u);
}
