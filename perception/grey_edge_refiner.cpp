#include "perception/grey_edge_refiner.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <optional>
#include <span>

namespace vsgrasp::perception {
namespace {

using geometry::Vec2;

constexpr double kMaxSideK = 0.85;      // brighter thin sides are too close to the top to unmix from noise
constexpr int kChunk = 8;               // profiles averaged for the thin-side analysis
constexpr double kSideAgreement = 0.6;  // fraction of the chunks that must show a thin side's band
constexpr double kStrongDeficit = 0.2;  // a chunk's band deficit above which single profiles find its centre
constexpr double kSymmetryPx = 3.0;     // the step's symmetry is checked this far either side [px]

double median(std::vector<double>& v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

void GreyEdgeRefiner::gather_profiles(const ShadedSegmentation& seg, const Frame& f) {
  const int hw = f.hw, reach = std::min(hw + kReach, kMaxSamples - 1 - hw);
  const cv::Rect& roi = seg.roi;
  count_ = 0;
  missing_ = 0;
  for (int i = f.i0; i <= f.i1; ++i) {
    const double minor0 = f.a_minor + (i - f.a_major) / f.d_major * f.d_minor;
    if (count_ == storage_.size()) storage_.emplace_back();
    Profile& p = storage_[count_];
    p.major = i;
    p.c0 = static_cast<int>(std::lround(minor0));
    p.predicted = (minor0 - p.c0) * f.s;
    p.last = hw;
    p.exit = -1;
    bool complete = true;
    for (int m = -hw; m <= reach; ++m) {
      if (m > hw && (p.exit < 0 ? m > hw + kReach : m > p.exit + 4)) break;
      const int j = p.c0 + f.s * m;
      const int x = (f.horizontal ? i : j) - roi.x, y = (f.horizontal ? j : i) - roi.y;
      if (x < 0 || y < 0 || x >= roi.width || y >= roi.height) {
        complete = m > hw;
        break;
      }
      const float* c = seg.smoothed.ptr<float>(y) + 3 * x;
      p.col[m + hw] = Eigen::Vector3f(c[0], c[1], c[2]);
      p.top[m + hw] = seg.top.at<std::uint8_t>(y, x) != 0;
      p.sil[m + hw] = seg.silhouette.at<std::uint8_t>(y, x) != 0;
      if (p.exit < 0 && m >= 1 && !p.sil[m + hw]) p.exit = m;
      p.last = m;
    }
    if (!complete) {
      ++missing_;
      continue;
    }
    p.inside = 0.5f * (p.col[0] + p.col[1]);
    const int o = p.exit >= 0 ? std::min(p.exit + 4, p.last) : hw;  // the outside pair ends here
    p.outside = 0.5f * (p.col[o - 1 + hw] + p.col[o + hw]);
    p.with_outside = p.exit >= 0 && p.outside.norm() > 20.0f;
    ++count_;
  }
}

// The inside and outside colours from two samples each are noisy, and the unmixing depends on them
// non-linearly: average each over the ±kRefWindow neighbouring profiles of the same kind whose colour is
// within 4 σ + 10 levels of its own (so a shadow's boundary along the edge stays sharp).
void GreyEdgeRefiner::smooth_references(std::span<Profile> profiles, double noise) {
  const double tol = 4.0 * noise * std::sqrt(3.0) + 10.0;
  refs_.resize(2 * profiles.size());
  for (std::size_t j = 0; j < profiles.size(); ++j) {
    Eigen::Vector3f in = Eigen::Vector3f::Zero(), out = Eigen::Vector3f::Zero();
    int n_in = 0, n_out = 0;
    const std::size_t lo = j >= kRefWindow ? j - kRefWindow : 0;
    for (std::size_t q = lo; q < profiles.size() && q <= j + kRefWindow; ++q) {
      if ((profiles[q].inside - profiles[j].inside).norm() < tol) {
        in += profiles[q].inside;
        ++n_in;
      }
      if (profiles[q].with_outside == profiles[j].with_outside &&
          (profiles[q].outside - profiles[j].outside).norm() < tol) {
        out += profiles[q].outside;
        ++n_out;
      }
    }
    refs_[2 * j] = in / static_cast<float>(n_in);
    refs_[2 * j + 1] = out / static_cast<float>(n_out);
  }
  for (std::size_t j = 0; j < profiles.size(); ++j) {
    profiles[j].inside = refs_[2 * j];
    profiles[j].outside = refs_[2 * j + 1];
  }
}

void GreyEdgeRefiner::unmix(Profile& p, int hw) const {
  const Eigen::Vector3f body = 255.0f * opt_.object_rgb;
  const Eigen::Vector3f white = Eigen::Vector3f::Constant(255.0f);
  bool three = false;
  if (p.with_outside) {
    Eigen::Matrix3f basis;
    basis << body, p.outside, white;
    if (std::abs(basis.determinant()) > 0.02f * body.norm() * p.outside.norm() * white.norm()) {
      const Eigen::Matrix3f inv = basis.inverse();
      p.dual_p = inv.row(0).transpose();
      p.dual_l = inv.row(1).transpose();
      three = true;
    }
  }
  if (!three) {
    // (object, outside) when the outside counts but is nearly white-ish, else (object, white)
    const Eigen::Vector3f other = p.with_outside ? p.outside : white;
    Eigen::Matrix<float, 3, 2> b2;
    b2 << body, other;
    const Eigen::Matrix<float, 2, 3> pinv = (b2.transpose() * b2).inverse() * b2.transpose();
    p.dual_p = pinv.row(0).transpose();
    p.dual_l = p.with_outside ? Eigen::Vector3f(pinv.row(1).transpose()) : Eigen::Vector3f::Zero();
  }
  p.p_in = p.dual_p.dot(p.inside);
  for (int m = 0; m <= p.last + hw; ++m) {
    p.amount[m] = p.p_in > 0 ? p.dual_p.dot(p.col[m]) / p.p_in : 0.0f;
    p.outside_amount[m] = p.dual_l.dot(p.col[m]);
  }
}

// The band's centre between samples lo and hi of a profile (or a chunk's mean): the largest deficit,
// moved by the parabola through it and its neighbours (by ±½ at most); the deficit and lean there.
struct GreyEdgeRefiner::BandCentre {
  double deficit = 0, lean = 0, x = 0;
};

template <class Deficit, class Lean>
GreyEdgeRefiner::BandCentre GreyEdgeRefiner::band_centre(const Deficit& dfn, const Lean& lfn, int lo,
                                                         int hi) {
  int best = lo;
  for (int g = lo; g <= hi; ++g)
    if (dfn(g) > dfn(best)) best = g;
  const double dm = dfn(best - 1), d0 = dfn(best), dp = dfn(best + 1);
  const double curv = dm - 2 * d0 + dp;
  const double w = curv < 0 ? std::clamp(0.5 * (dm - dp) / curv, -0.5, 0.5) : 0.0;
  BandCentre c;
  c.deficit = d0 + 0.5 * w * (dp - dm) + 0.5 * w * w * curv;
  const double l0 = lfn(best), l1 = lfn(best + (w >= 0 ? 1 : -1));
  c.lean = l0 + std::abs(w) * (l1 - l0);
  c.x = best + w;
  return c;
}

// kChunk profiles' deficits and leans aligned on the current line (grid g = m − predicted) and summed,
// with each profile's own k (at its own band centre; −1: none).
struct GreyEdgeRefiner::ChunkSum {
  std::array<double, kMaxSamples> def{}, lean{};
  std::array<int, kMaxSamples> cnt{};
  std::array<double, kChunk> own_k{};
  int end = 0, n = 0;  // the last grid index all profiles reach, the profiles summed
};

// What the chunks along the edge showed: each chunk's band deficit and lean, the single profiles' k
// estimates, and the deficit's noise gain summed over the profiles used.
struct GreyEdgeRefiner::ThinSide {
  std::vector<double> deficits, leans, ks;
  double d_noise = 0;
  int used = 0;
};

std::optional<double> GreyEdgeRefiner::wide_side_k(const ShadedSegmentation& seg, const Frame& f,
                                                   const Vec2& a) const {
  const std::span<const Profile> profiles(storage_.data(), count_);
  std::vector<double> p_top, core;
  for (const Profile& p : profiles) p_top.push_back(p.p_in);
  const double top_level = median(p_top) * (255.0 * opt_.object_rgb.cast<double>()).norm();
  for (double t = f.t_lo; t <= f.t_hi; t += 1.0)
    for (int dist = 1; dist <= f.hw + kReach; ++dist) {
      const Vec2 q = a + t * f.d + static_cast<double>(dist) * f.n;
      const int x = static_cast<int>(std::lround(q.x())) - seg.roi.x,
                y = static_cast<int>(std::lround(q.y())) - seg.roi.y;
      if (x < 0 || y < 0 || x >= seg.roi.width || y >= seg.roi.height) break;
      if (!seg.silhouette.at<std::uint8_t>(y, x)) break;
      if (seg.side_core.at<std::uint8_t>(y, x)) core.push_back(seg.brightness.at<float>(y, x));
    }
  if (core.size() >= 8 && top_level > 0) return std::clamp(median(core) / top_level, 0.0, kMaxSideK);
  return std::nullopt;
}

// Phase 1 of a chunk: each usable profile's own band centre and k, its deficit and lean interpolated onto
// the grid aligned on the current line and summed; the deficit's noise gain into the edge's evidence.
void GreyEdgeRefiner::sum_chunk(std::span<const Profile> chunk, int hw, ChunkSum& sum, ThinSide& side) const {
  sum.end = kMaxSamples - 2 - hw;
  for (std::size_t j = 0; j < chunk.size(); ++j) {
    const Profile& p = chunk[j];
    if (!p.with_outside || !(p.p_in > 0)) continue;
    const int last = std::min(p.last, p.exit + 3);  // up to the outside pair
    sum.end = std::min(sum.end, last - 1);
    const auto dfn = [&](int m) { return 1.0 - p.amount[m + hw] - p.outside_amount[m + hw]; };
    const auto lfn = [&](int m) { return static_cast<double>(p.amount[m + hw] - p.outside_amount[m + hw]); };
    const BandCentre own = band_centre(dfn, lfn, -1, last - 1);
    sum.own_k[j] = own.lean > 0 && own.lean + own.deficit > 0 ? own.lean / (own.lean + own.deficit) : -1.0;
    const double u = p.predicted - std::floor(p.predicted);
    const int base = static_cast<int>(std::floor(p.predicted));
    for (int g = -2; g < last; ++g) {
      const int m = g + base;
      if (m < -hw || m + 1 > last) continue;
      sum.def[g + hw] += (1 - u) * dfn(m) + u * dfn(m + 1);
      sum.lean[g + hw] += (1 - u) * lfn(m) + u * lfn(m + 1);
      ++sum.cnt[g + hw];
    }
    side.d_noise += (p.dual_p / p.p_in + p.dual_l).norm();
    ++side.used;
    ++sum.n;
  }
}

// Phase 2: the chunk's mean deficit and lean on the grid, and their band centre.
GreyEdgeRefiner::BandCentre GreyEdgeRefiner::chunk_centre(ChunkSum& sum, int hw) {
  for (int g = -2; g <= sum.end + 1; ++g)
    if (sum.cnt[g + hw] > 0) {
      sum.def[g + hw] /= sum.cnt[g + hw];
      sum.lean[g + hw] /= sum.cnt[g + hw];
    }
  return band_centre([&](int g) { return sum.def[g + hw]; }, [&](int g) { return sum.lean[g + hw]; }, -1,
                     sum.end);
}

// Phase 3: each profile's k, at its own largest deficit where the band is dark (a strong deficit: the
// peak stands out of the noise), else at the chunk's band centre (in its own samples: x + predicted).
void GreyEdgeRefiner::chunk_ks(std::span<const Profile> chunk, int hw, const ChunkSum& sum,
                               const BandCentre& centre, std::vector<double>& ks) const {
  for (std::size_t j = 0; j < chunk.size(); ++j) {
    const Profile& p = chunk[j];
    if (!p.with_outside || !(p.p_in > 0)) continue;
    if (centre.deficit >= kStrongDeficit) {
      if (sum.own_k[j] >= 0) ks.push_back(sum.own_k[j]);
      continue;
    }
    const double x = centre.x + p.predicted;
    const int m = static_cast<int>(std::floor(x));
    if (m < -hw || m + 1 > std::min(p.last, p.exit + 3)) continue;
    const double u = x - m;
    const auto at = [&](int q) { return std::array<double, 2>{p.amount[q + hw], p.outside_amount[q + hw]}; };
    const auto v0 = at(m), v1 = at(m + 1);
    const double pm = (1 - u) * v0[0] + u * v1[0], lm = (1 - u) * v0[1] + u * v1[1];
    const double dj = 1.0 - pm - lm, lj = pm - lm;
    if (lj > 0 && lj + dj > 0) ks.push_back(lj / (lj + dj));
  }
}

double GreyEdgeRefiner::thin_side_k(const Frame& f) const {
  const std::span<const Profile> profiles(storage_.data(), count_);
  ThinSide side;
  for (std::size_t c = 0; c + kChunk <= profiles.size(); c += kChunk) {
    const std::span<const Profile> chunk = profiles.subspan(c, kChunk);
    ChunkSum sum;
    sum_chunk(chunk, f.hw, sum, side);
    if (sum.n < kChunk / 2 || sum.end < 1) continue;
    const BandCentre centre = chunk_centre(sum, f.hw);
    side.deficits.push_back(centre.deficit);
    side.leans.push_back(centre.lean);
    chunk_ks(chunk, f.hw, sum, centre, side.ks);
  }
  if (side.deficits.empty() || side.used == 0 || side.ks.empty()) return 0.0;
  // a side face spans the whole edge: most chunks must show its band (a significant deficit, a positive
  // lean); where the band is the cube's shadow over part of the edge, or nothing, k = 0
  const double chunk_noise = f.noise * side.d_noise / side.used / std::sqrt(static_cast<double>(kChunk));
  std::size_t agree = 0;
  for (std::size_t i = 0; i < side.deficits.size(); ++i)
    agree += side.deficits[i] > std::max(0.05, 3.0 * chunk_noise) && side.leans[i] > 0;
  if (agree < kSideAgreement * side.deficits.size()) return 0.0;
  const double k = median(side.ks);
  return k > kMaxSideK ? 0.0 : std::max(0.0, k);
}

double GreyEdgeRefiner::side_brightness(const ShadedSegmentation& seg, const Frame& f, const Vec2& a) {
  // a wide side: its core pixels in a band beyond the edge
  if (const std::optional<double> k = wide_side_k(seg, f, a)) return *k;
  // a thin side. A top–background mixture has p / p_top + λ = 1; a band of a third colour lowers that
  // sum (the deficit D). At the band's centre (the largest D; a symmetric blur leaves as much top as
  // background there, f_top = λ) a side face (object colour) leaves a lean p / p_top − λ = f_side k > 0
  // and D = f_side (1 − k), so k = lean / (lean + D); the cube's shadow on the background (p ≈ 0) leaves
  // a negative lean. Whether there is a side: the deficit and lean on profiles averaged in chunks of
  // kChunk along the edge after aligning them on the current line (grid g = m − predicted), in most
  // chunks; k: the median of the single profiles' estimates (centre by the parabola through the largest
  // D and its neighbours; for weak bands, where noise moves that peak, at the chunk's band centre).
  return thin_side_k(f);
}

GreyEdgeRefiner::Frame GreyEdgeRefiner::edge_frame(const ShadedSegmentation& seg, const Vec2& a,
                                                   const Vec2& b, int half_width) const {
  Frame f;
  f.hw = std::min(half_width, kMaxHalfWidth);
  const double len = (b - a).norm();
  f.d = (b - a) / len;
  f.n = Vec2(f.d.y(), -f.d.x());  // outward for a clockwise-on-screen polygon
  f.horizontal = std::abs(f.d.x()) >= std::abs(f.d.y());
  f.a_major = f.horizontal ? a.x() : a.y();
  f.d_major = f.horizontal ? f.d.x() : f.d.y();
  f.a_minor = f.horizontal ? a.y() : a.x();
  f.d_minor = f.horizontal ? f.d.y() : f.d.x();
  f.n_minor = std::abs(f.horizontal ? f.n.y() : f.n.x());
  f.s = (f.horizontal ? f.n.y() : f.n.x()) > 0 ? 1 : -1;
  f.t_lo = opt_.corner_exclusion_px;
  f.t_hi = len - opt_.corner_exclusion_px;
  const double m0 = f.a_major + f.d_major * f.t_lo, m1 = f.a_major + f.d_major * f.t_hi;
  f.i0 = static_cast<int>(std::ceil(std::min(m0, m1)));
  f.i1 = static_cast<int>(std::floor(std::max(m0, m1)));
  f.noise = seg.smoothed_noise_sigma;
  return f;
}

// The top's fraction along each profile: f = (p / p_top − (1 − λ) k) / (1 − k), λ = 0 against an
// object-coloured outside; rise = 1 − f goes from 0 inside to 1 outside. With it each profile's noise
// gain, its step's contrast and whether that is enough to find the edge.
void GreyEdgeRefiner::top_fractions(std::span<Profile> profiles, const Frame& f, double k) const {
  const int hw = f.hw;
  const double min_contrast = std::max(opt_.min_edge_contrast, 4.0 * f.noise);
  const Eigen::Vector3f body = 255.0f * opt_.object_rgb;
  for (Profile& p : profiles) {
    const double span = p.p_in * (1.0 - k);
    // the background's share λ counts within the blur of the silhouette's outline only (before that it is
    // 0 but for noise): from lambda_from on
    const int lambda_from = p.with_outside ? p.exit - 4 : kMaxSamples;
    // f's noise per grey level of one channel at the edge (m ≈ 0): colour · (dual_p / p_in [+ k dual_l]) /
    // (1 − k)
    const Eigen::Vector3f dual_f =
        p.dual_p / p.p_in + static_cast<float>(lambda_from <= 1 ? k : 0.0) * p.dual_l;
    p.gain = p.p_in > 0 ? dual_f.norm() / (1.0 - k) : 1e9;
    // the step: from the top's colour to what lies right beyond it (the side face's, or the outside's)
    const Eigen::Vector3f beyond = k > 0 ? Eigen::Vector3f(static_cast<float>(k * p.p_in) * body) : p.outside;
    p.contrast = (p.inside - beyond).norm();
    p.usable = span > 0 && p.contrast >= min_contrast;
    for (int m = 0; m < 2 * hw + 1; ++m) {
      const double share = m - hw >= lambda_from ? 1.0 - p.outside_amount[m] : 1.0;  // 1 − λ
      p.rise[m] = static_cast<float>(1.0 - (p.amount[m] - share * k) / (1.0 - k));
    }
  }
}

// Binary mask: the inside → outside transition nearest the current line, midway between the two pixel
// centres; into pts_ and sigma_, false when there is none within the profile.
bool GreyEdgeRefiner::mask_edge_point(const Profile& p, const Frame& f) {
  const int hw = f.hw;
  double x_best = 0, best_dist = 1e9;
  for (int m = -hw; m < hw; ++m)
    if (p.top[m + hw] && !p.top[m + 1 + hw] && std::abs(m + 0.5 - p.predicted) < best_dist) {
      best_dist = std::abs(m + 0.5 - p.predicted);
      x_best = m + 0.5;
    }
  if (best_dist > hw) return false;
  pts_.push_back(f.horizontal ? Vec2(p.major, p.c0 + f.s * x_best) : Vec2(p.c0 + f.s * x_best, p.major));
  sigma_.push_back(0.29 * f.n_minor);
  return true;
}

// Profile j's rise averaged with its usable neighbours' along the edge (one row or column either side),
// their mean centre, the current line in the mean's steps and the summed squared noise gains.
struct GreyEdgeRefiner::MeanRise {
  std::array<float, kMaxSamples> rise;
  double c0 = 0, predicted = 0, gain2 = 0;
  int n = 0;
};

GreyEdgeRefiner::MeanRise GreyEdgeRefiner::mean_rise(std::span<const Profile> profiles, std::size_t j,
                                                     const Frame& f) {
  const Profile& p = profiles[j];
  const int hw = f.hw;
  MeanRise r;
  r.rise.fill(0);
  for (std::size_t q = (j > 0 ? j - 1 : 0); q <= j + 1 && q < profiles.size(); ++q) {
    const Profile& o = profiles[q];
    if (!o.usable || std::abs(o.major - p.major) > 1) continue;
    for (int m = 0; m < 2 * hw + 1; ++m) r.rise[m] += o.rise[m];
    r.c0 += o.c0;
    r.predicted += o.predicted + (o.c0 - p.c0) * f.s;
    r.gain2 += o.gain * o.gain;
    ++r.n;
  }
  for (int m = 0; m < 2 * hw + 1; ++m) r.rise[m] /= r.n;
  r.c0 /= r.n;
  r.predicted = (r.predicted / r.n) - (r.c0 - p.c0) * f.s;
  return r;
}

// Grey levels: where the mean rise crosses ½ rising (inside → outside), nearest the current line, by
// linear interpolation; into pts_, sigma_ (the mean rise's noise over its slope), contrast_ and
// asymmetry_. False for an unusable profile or one without such a crossing.
bool GreyEdgeRefiner::grey_edge_point(std::span<const Profile> profiles, std::size_t j, const Frame& f) {
  const Profile& p = profiles[j];
  if (!p.usable) return false;
  const int hw = f.hw;
  const MeanRise r = mean_rise(profiles, j, f);
  double x_best = 0, best_dist = 1e9, slope = 0;
  for (int m = -hw + 1; m < hw - 1; ++m) {
    const double r0 = r.rise[m + hw] - 0.5, r1 = r.rise[m + 1 + hw] - 0.5;
    if (r0 > 0 || r1 < 0 || r1 == r0) continue;  // rising crossings only: inside → outside
    const double x = m + r0 / (r0 - r1);
    if (std::abs(x - r.predicted) < best_dist) {
      best_dist = std::abs(x - r.predicted);
      x_best = x;
      slope = r1 - r0;
    }
  }
  if (best_dist > hw) return false;
  slope = std::max(slope, 1.0 / (2.0 * hw));
  const double minor = r.c0 + f.s * x_best;
  pts_.push_back(f.horizontal ? Vec2(p.major, minor) : Vec2(minor, p.major));
  // noise of the mean rise: each profile's gain, the average of n; √1.5 for the levels' own noise
  sigma_.push_back(f.noise * std::sqrt(r.gain2) / r.n * std::sqrt(1.5) / slope * f.n_minor);
  contrast_.push_back(p.contrast);
  // a single blurred step is symmetric about its ½ crossing: rise(x − d) + rise(x + d) = 1
  const auto rise_at = [&](double x) {
    const int m = static_cast<int>(std::floor(x));
    const double u = x - m;
    return (1 - u) * r.rise[m + hw] + u * r.rise[m + 1 + hw];
  };
  if (x_best - kSymmetryPx >= -hw && x_best + kSymmetryPx + 1 <= hw)
    asymmetry_.push_back(1.0 - rise_at(x_best - kSymmetryPx) - rise_at(x_best + kSymmetryPx));
  return true;
}

// Edge points: where the mean rise of a profile and its neighbours along the edge crosses ½ (nearest to
// the current line; for a straight edge the neighbours' crossings average to this profile's), or the
// binary mask's transition. Returns the profiles without one, those gather_profiles dropped included.
int GreyEdgeRefiner::edge_points(std::span<const Profile> profiles, const Frame& f) {
  pts_.clear();
  sigma_.clear();
  contrast_.clear();
  asymmetry_.clear();
  int missing = missing_;
  for (std::size_t j = 0; j < profiles.size(); ++j) {
    const bool found =
        opt_.grey_level_edges ? grey_edge_point(profiles, j, f) : mask_edge_point(profiles[j], f);
    if (!found) ++missing;
  }
  return missing;
}

// The total-least-squares line through pts_; outliers (far from it for their expected noise) dropped and
// the line refitted once; chi and the median contrast. False when fewer than 3 (inlying) points remain.
bool GreyEdgeRefiner::fit_edge_line(const Frame& f, int missing, RefinedEdge& out) {
  out.fit.dir = f.d;
  out.fit.missing = missing;
  out.outliers = 0;
  out.chi = 0;
  out.contrast = 0;
  if (pts_.size() < 3) return false;
  geometry::fit_line(pts_, out.fit);
  const auto dist = [](const Vec2& p, const geometry::EdgeFit& fit) {
    return std::abs((p - fit.point).dot(Vec2(fit.dir.y(), -fit.dir.x())));
  };
  const double model2 = opt_.model_error_px * opt_.model_error_px;
  inliers_.clear();
  inlier_sigma_.clear();
  for (std::size_t q = 0; q < pts_.size(); ++q) {
    const double sd = std::sqrt(sigma_[q] * sigma_[q] + model2);
    if (dist(pts_[q], out.fit) > std::max(opt_.min_outlier_px, opt_.outlier_sigma * sd)) continue;
    inliers_.push_back(pts_[q]);
    inlier_sigma_.push_back(sd);
  }
  out.outliers = static_cast<int>(pts_.size() - inliers_.size());
  if (inliers_.size() < 3) return false;
  if (out.outliers > 0) {
    const int points = out.fit.points;
    geometry::fit_line(inliers_, out.fit);
    out.fit.points = points;
  }
  double chi2 = 0;
  for (std::size_t q = 0; q < inliers_.size(); ++q) {
    const double r = dist(inliers_[q], out.fit) / inlier_sigma_[q];
    chi2 += r * r;
  }
  out.chi = std::sqrt(chi2 / inliers_.size());
  if (!contrast_.empty()) out.contrast = median(contrast_);
  return true;
}

bool GreyEdgeRefiner::refine_edge(const ShadedSegmentation& seg, const Vec2& a, const Vec2& b, int half_width,
                                  RefinedEdge& out) {
  const Frame f = edge_frame(seg, a, b, half_width);
  // profiles across the edge, their reference colours smoothed along it, unmixed
  gather_profiles(seg, f);
  const std::span<Profile> profiles(storage_.data(), count_);
  smooth_references(profiles, f.noise);
  for (Profile& p : profiles) unmix(p, f.hw);
  // a side face beyond the edge (its brightness relative to the top's), then the top's fraction
  const double k = opt_.grey_level_edges ? side_brightness(seg, f, a) : 0.0;
  out.side_k = k;
  top_fractions(profiles, f, k);
  // the edge points
  const int missing = edge_points(profiles, f);
  // a band between the top and the edge found (a side face too close to the top's brightness to be
  // split off, left in with the top) breaks the symmetry by −(1 − its brightness): the corners would be
  // wrong
  out.asymmetry = asymmetry_.empty() ? 0.0 : median(asymmetry_);
  // the edge's line
  return fit_edge_line(f, missing, out);
}

bool GreyEdgeRefiner::refine(const ShadedSegmentation& seg, std::array<Vec2, 4>& quad,
                             std::array<RefinedEdge, 4>& edges, std::string_view& reason) {
  // the first pass searches wider: the hull's corners are blunt by a few pixels under blur
  for (int pass = 0; pass < 2; ++pass) {
    const int hw = opt_.search_half_width_px + (pass == 0 ? kFirstPassExtra : 0);
    for (int k = 0; k < 4; ++k)
      if (!refine_edge(seg, quad[k], quad[(k + 1) % 4], hw, edges[k])) {
        reason = edges[k].fit.points + edges[k].fit.missing >= 3 ? kGaps : kTooFewPoints;
        return false;
      }
    for (int k = 0; k < 4; ++k)
      if (!geometry::intersect(edges[(k + 3) % 4].fit, edges[k].fit, quad[k])) {  // corner k = edges k−1, k
        reason = "parallel adjacent edges";
        return false;
      }
  }
  return true;
}

}  // namespace vsgrasp::perception
