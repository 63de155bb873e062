#include <catch2/catch.hpp>
#include <random>
#include <vector>

#include "methods/texture/running_moments.h"
#include "methods/texture/similarity_tests.h"

using namespace stenomap::texture;

namespace {
RunningMoments direct(const std::vector<double>& x) {
  RunningMoments m;
  m.n = double(x.size());
  for (double v : x) m.mean += v / m.n;
  for (double v : x) {
    double d = v - m.mean;
    m.m2 += d * d;
    m.m3 += d * d * d;
    m.m4 += d * d * d * d;
  }
  return m;
}
void require_close(const RunningMoments& a, const RunningMoments& b) {
  REQUIRE(a.n == b.n);
  REQUIRE(a.mean == Approx(b.mean).epsilon(1e-12));
  REQUIRE(a.m2 == Approx(b.m2).epsilon(1e-10));
  REQUIRE(a.m3 == Approx(b.m3).epsilon(1e-8).margin(1e-6));
  REQUIRE(a.m4 == Approx(b.m4).epsilon(1e-10));
}
}  // namespace

TEST_CASE("merging the moments of two samples equals the moments of their union", "[moments]") {
  std::mt19937 rng(3);
  std::gamma_distribution<double> skewed(2.0, 30.0);  // non-zero third moment
  std::vector<double> a(137), b(59);
  for (double& v : a) v = 1000 + skewed(rng);
  for (double& v : b) v = 1040 + skewed(rng);
  std::vector<double> all = a;
  all.insert(all.end(), b.begin(), b.end());
  require_close(merge(direct(a), direct(b)), direct(all));
}

TEST_CASE("moments from shifted power sums and one-by-one adding equal the direct computation", "[moments]") {
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(1200.0, 4.0);
  std::vector<double> x(500);
  double s1 = 0, s2 = 0, s3 = 0, s4 = 0, shift = 1190;
  RunningMoments added;
  for (double& v : x) {
    v = noise(rng);
    double d = v - shift;
    s1 += d, s2 += d * d, s3 += d * d * d, s4 += d * d * d * d;
    added.add(v);
  }
  require_close(moments_from_power_sums(500, shift, s1, s2, s3, s4), direct(x));
  require_close(added, direct(x));
}

TEST_CASE("Jarque-Bera uses the chi-squared(2) critical value and rejects a two-valued sample", "[tests]") {
  JarqueBeraTest jb(0.05);
  REQUIRE(jb.critical() == Approx(5.991).epsilon(1e-3));
  std::vector<double> two_valued(100);
  for (size_t i = 0; i < two_valued.size(); ++i) two_valued[i] = i % 2 ? 10 : 20;  // kurtosis 1
  REQUIRE_FALSE(jb.normal(direct(two_valued)));
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> normal(400);
  for (double& v : normal) v = noise(rng);
  REQUIRE(jb.normal(direct(normal)));
}

TEST_CASE("Welch's t-test uses Student-t critical values and separates different means", "[tests]") {
  WelchTest welch(0.05);
  REQUIRE(welch.critical(10.0) == Approx(2.228).epsilon(1e-3));
  REQUIRE(welch.critical(10.7) == Approx(2.228).epsilon(1e-3));  // rounded down: conservative
  REQUIRE(welch.critical(1e9) == Approx(1.960).epsilon(1e-3));
  std::mt19937 rng(2);
  std::normal_distribution<double> a(100.0, 5.0), b(110.0, 15.0);
  std::vector<double> xa(80), xb(40), xc(80);
  for (double& v : xa) v = a(rng);
  for (double& v : xb) v = b(rng);
  for (double& v : xc) v = a(rng);
  REQUIRE_FALSE(welch.same_mean(direct(xa), direct(xb)));
  REQUIRE(welch.same_mean(direct(xa), direct(xc)));
}
