#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numeric>
#include <thread>

#include "common/error.hpp"
#include "solver/track/psd_estimate.hpp"
#include "solver/track/synthesis.hpp"
#include "tests/common/error_message.hpp"

using namespace flexrail::track;
using ::testing::HasSubstr;

namespace {

using flexrail::test::message_of;

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = static_cast<double>(a.size());
  const double ma = std::accumulate(a.begin(), a.end(), 0.0) / n;
  const double mb = std::accumulate(b.begin(), b.end(), 0.0) / n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

SynthesisOptions options(double length, std::uint64_t seed) {
  SynthesisOptions o;
  o.length = length;
  o.seed = seed;
  return o;
}

}  // namespace

// D1/D2 σ on a 10 km record within 3% of the PSD integrals (the unit-suite twin of the 50 km
// validation test; at 10 km the band energy of a fixed-amplitude realization is within ~1%).
TEST(Synthesis, BandSigmasOnTenKilometres) {
  const Spectrum spectrum = Spectrum::fra(5);
  const IrregularityProfile p = synthesize(spectrum, options(10000.0, 4));
  for (Component c : kAllComponents)
    for (auto band : {kBandD1, kBandD2})
      EXPECT_NEAR(band_sigma(p.series(c), 0.25, band) / std::sqrt(spectrum.variance(c, band)), 1.0,
                  0.03)
          << component_name(c) << ' ' << band.lambda_min;
}

// A track-quality level: vertical σ_D1 = 1.2 mm on FRA class 4 scales every component alike.
TEST(Synthesis, ScalesToTargetSigma) {
  const Spectrum spectrum = Spectrum::fra(4);
  SynthesisOptions o = options(20000.0, 5);
  o.target = QualityTarget{Component::VerticalLevel, kBandD1, 1.2e-3};
  const IrregularityProfile p = synthesize(spectrum, o);
  EXPECT_NEAR(band_sigma(p.series(Component::VerticalLevel), o.step, kBandD1), 1.2e-3,
              0.03 * 1.2e-3);
  const double factor = target_spectrum(spectrum, o).scale();
  EXPECT_NEAR(target_spectrum(spectrum, o).variance(Component::Gauge, kBandD2),
              factor * spectrum.variance(Component::Gauge, kBandD2), 1e-12);
}

// Acceptance: the same (seed, realization) gives bit-identical series whatever the number of
// threads synthesizing at once (here 1 and 4 threads each making the same 8 realizations).
TEST(Synthesis, BitIdenticalOnAnyThreadCount) {
  const Spectrum spectrum = Spectrum::erri_b176(true);
  auto run = [&](int threads) {
    std::vector<IrregularityProfile> out(8);
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        for (int r = t; r < 8; r += threads) {
          SynthesisOptions o = options(2000.0, 42);
          o.realization = static_cast<std::uint64_t>(r);
          out[static_cast<std::size_t>(r)] = synthesize(spectrum, o);
        }
      });
    for (auto& th : pool) th.join();
    return out;
  };
  const auto one = run(1), four = run(4);
  for (std::size_t r = 0; r < 8; ++r)
    for (Component c : kAllComponents) {
      const auto &a = one[r].series(c), &b = four[r].series(c);
      ASSERT_EQ(a.size(), b.size());
      EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
    }
  // And a different realization index differs.
  EXPECT_NE(one[0].series(Component::VerticalLevel)[100],
            one[1].series(Component::VerticalLevel)[100]);
}

// Acceptance: different streams are uncorrelated, |ρ| < 0.05 over 2 km. The raw series cannot
// show it for one pair: their power sits in a few dozen long waves, so the sample ρ of two
// independent 2 km series spreads with σ ≈ 0.1. What must hold is that the phases each stream
// draws are independent, which is tested on the whitened series (every in-band cosine with unit
// amplitude, i.e. the same synthesis from a flat spectrum over 3–25 m, ~580 cosines in 2 km:
// σ_ρ ≈ 0.04). Averaged over 16 seeds, σ of the mean ρ is ≈ 0.01, so |mean ρ| < 0.05 holds with
// a wide margin when streams are independent and fails when two streams share phases (ρ = 1).
TEST(Synthesis, StreamsAreUncorrelated) {
  const std::string path = std::string(FLEXRAIL_TEST_BINARY_DIR) + "/flat_spectrum.csv";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs(
        "# psd_unit: m^2/(rad/m)\nwavelength_m,vertical_level,alignment,cross_level,gauge\n"
        "1,1e-6,1e-6,1e-6,1e-6\n200,1e-6,1e-6,1e-6,1e-6\n",
        f);
    std::fclose(f);
  }
  const Spectrum flat = Spectrum::from_table(path);
  double sum[kComponentCount][kComponentCount] = {};
  double sum_realizations = 0.0;
  const int seeds = 16;
  for (int seed = 0; seed < seeds; ++seed) {
    SynthesisOptions o = options(2000.0, static_cast<std::uint64_t>(seed));
    o.band = kBandD1;
    const auto p = synthesize(flat, o);
    o.realization = 1;
    const auto q = synthesize(flat, o);
    for (int a = 0; a < kComponentCount; ++a)
      for (int b = a + 1; b < kComponentCount; ++b)
        sum[a][b] +=
            correlation(p.series(static_cast<Component>(a)), p.series(static_cast<Component>(b)));
    sum_realizations +=
        correlation(p.series(Component::VerticalLevel), q.series(Component::VerticalLevel));
  }
  for (int a = 0; a < kComponentCount; ++a)
    for (int b = a + 1; b < kComponentCount; ++b) EXPECT_LT(std::abs(sum[a][b] / seeds), 0.05);
  EXPECT_LT(std::abs(sum_realizations / seeds), 0.05);
}

TEST(Synthesis, BadInputMessages) {
  const Spectrum s = Spectrum::erri_b176(true);
  SynthesisOptions o = options(1000.0, 1);
  o.step = 0.0;
  EXPECT_THAT(message_of([&] { synthesize(s, o); }), HasSubstr("step 0 m must be positive"));
  o.step = 2.0;
  EXPECT_THAT(message_of([&] { synthesize(s, o); }), HasSubstr("needs step <= 1.5 m"));
  o = options(100.0, 1);
  EXPECT_THAT(message_of([&] { synthesize(s, o); }),
              HasSubstr("length 100 m is shorter than the longest wavelength 150 m"));
  o = options(1000.0, 1);
  o.band = {0.5, 150.0};
  EXPECT_THAT(message_of([&] { synthesize(s, o); }), HasSubstr("outside the validity"));
  o = options(1000.0, 1);
  o.target = QualityTarget{Component::VerticalLevel, kBandD1, -1.0};
  EXPECT_THAT(message_of([&] { synthesize(s, o); }), HasSubstr("must be positive"));
}
