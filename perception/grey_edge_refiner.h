// kShading, step 3: sub-pixel edge lines of the top face's quad from grey levels. Along each edge, one
// profile per pixel of its major axis across it (±search_half_width_px, and on outwards to the background
// past a side face) on the smoothed image. Each sample is unmixed into its amount of the object colour
// (basis: object colour, outside colour, white, so a white highlight drops out); with a side face beyond
// the edge (its brightness relative to the top's, k, from its pixels or, for a thin one, from the band's
// centre in the profiles) the top's own fraction follows. The edge point is where that fraction, averaged
// over the profile and its two neighbours along the edge, falls through ½ (linear interpolation); a
// total-least-squares line per edge, outliers dropped once; adjacent lines intersect at the corners.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "perception/corner_detector_options.h"
#include "perception/polygon_geometry.h"
#include "perception/shaded_face_segmenter.h"

namespace vsgrasp::perception {

struct RefinedEdge {
  geometry::EdgeFit fit;  // fit.missing = profiles without a transition
  int outliers = 0;       // points dropped from the fit (far from the line for their expected noise)
  double chi = 0;         // RMS of (distance from the line / expected noise) over the inliers
  double contrast = 0;    // median step between the top and what lies beyond, after unmixing [grey levels]
  double side_k = 0;      // a side face's brightness relative to the top's, unmixed (0: none, or a shadow)
  double asymmetry = 0;  // median 1 − rise(x − 3) − rise(x + 3) about the edge points (0: a single step)
};

/// Not thread-safe (scratch buffers).
class GreyEdgeRefiner {
 public:
  explicit GreyEdgeRefiner(const ShadingOptions& options) : opt_(options) {}

  /// Refines `quad` (clockwise on screen, image pixels) in place, twice (the second pass searches around
  /// the first pass's lines). Returns false, with `reason`, when an edge has fewer than 3 (inlying)
  /// points (kGaps when it had 3 profiles or more but too few showed the step, kTooFewPoints when it had
  /// fewer) or two adjacent lines are parallel.
  static constexpr std::string_view kGaps = "edge gaps";
  static constexpr std::string_view kTooFewPoints = "fewer than 3 edge points";
  bool refine(const ShadedSegmentation& seg, std::array<geometry::Vec2, 4>& quad,
              std::array<RefinedEdge, 4>& edges, std::string_view& reason);

 private:
  static constexpr int kMaxHalfWidth = 20;
  static constexpr int kFirstPassExtra = 4;  // the first pass's window is this much wider
  static constexpr int kReach = 12;  // samples beyond +hw, looking for the background past a side face
  static constexpr int kMaxSamples = 2 * kMaxHalfWidth + kReach + 1;
  static constexpr std::size_t kRefWindow = 4;  // profiles either side averaged for the reference colours

  /// One edge's frame: direction, outward normal, which image axis it follows, the profiles' range.
  struct Frame {
    geometry::Vec2 d, n;
    bool horizontal = true;
    double a_major = 0, d_major = 1, a_minor = 0, d_minor = 0, t_lo = 0, t_hi = 0, noise = 0;
    double n_minor = 1;  // distance across the edge per profile step
    int s = 1, hw = 6, i0 = 0, i1 = -1;
  };
  struct Profile {
    int major = 0, c0 = 0;      // the pixel row/column along the edge, the profile's centre across it
    double predicted = 0;       // the current line, in profile steps from c0 (outward positive)
    int last = 0;               // samples m ∈ [−hw, last] (index m + hw)
    int exit = -1;              // the first m ≥ 1 outside the silhouette (−1: none up to last)
    bool with_outside = false;  // the outside colour is the background's (not a side face's, not black)
    std::array<Eigen::Vector3f, kMaxSamples> col;
    std::array<bool, kMaxSamples> top, sil;
    Eigen::Vector3f inside, outside;  // the mean colour of the two samples at either end
    Eigen::Vector3f dual_p, dual_l;   // colour · dual = its amount of the object colour, of the outside's
    double p_in = 0;                  // the inside colour's amount of the object colour
    std::array<float, kMaxSamples> amount, outside_amount;  // p / p_in and λ per sample
    std::array<float, kMaxSamples> rise;                    // 1 − the top's fraction
    double side_k = 0;    // the side face's relative brightness where one lies beyond the edge, else 0
    double gain = 0;      // noise of the top's fraction per grey level of one channel
    double contrast = 0;  // colour distance from the top to what lies right beyond it [grey levels]
    bool usable = false;
  };

  struct BandCentre;  // a band's centre across the edge: its deficit, lean and position
  struct ChunkSum;    // kChunk profiles aligned on the current line and summed
  struct ThinSide;    // what the chunks along an edge showed of a thin side face
  struct MeanRise;    // a profile's rise averaged with its neighbours'

  /// One edge a → b: its frame, its profiles, a side face beyond it, its points and its line.
  bool refine_edge(const ShadedSegmentation& seg, const geometry::Vec2& a, const geometry::Vec2& b,
                   int half_width, RefinedEdge& out);
  Frame edge_frame(const ShadedSegmentation& seg, const geometry::Vec2& a, const geometry::Vec2& b,
                   int half_width) const;
  void gather_profiles(const ShadedSegmentation& seg, const Frame& f);
  void smooth_references(std::span<Profile> profiles, double noise);
  void unmix(Profile& p, int hw) const;

  /// The side face's brightness relative to the top's beyond the edge (0: none): a wide side's from its
  /// core pixels, else a thin side's from the profiles.
  double side_brightness(const ShadedSegmentation& seg, const Frame& f, const geometry::Vec2& a);
  std::optional<double> wide_side_k(const ShadedSegmentation& seg, const Frame& f,
                                    const geometry::Vec2& a) const;
  double thin_side_k(const Frame& f) const;
  void sum_chunk(std::span<const Profile> chunk, int hw, ChunkSum& sum, ThinSide& side) const;
  static BandCentre chunk_centre(ChunkSum& sum, int hw);
  void chunk_ks(std::span<const Profile> chunk, int hw, const ChunkSum& sum, const BandCentre& centre,
                std::vector<double>& ks) const;
  template <class Deficit, class Lean>
  static BandCentre band_centre(const Deficit& deficit, const Lean& lean, int lo, int hi);

  void top_fractions(std::span<Profile> profiles, const Frame& f, double k) const;
  int edge_points(std::span<const Profile> profiles, const Frame& f);
  bool mask_edge_point(const Profile& p, const Frame& f);
  bool grey_edge_point(std::span<const Profile> profiles, std::size_t j, const Frame& f);
  static MeanRise mean_rise(std::span<const Profile> profiles, std::size_t j, const Frame& f);
  bool fit_edge_line(const Frame& f, int missing, RefinedEdge& out);

  ShadingOptions opt_;
  std::vector<Profile> storage_;  // profiles [0, count_) of the current edge; reused
  std::size_t count_ = 0;
  int missing_ = 0;
  std::vector<geometry::Vec2> pts_, inliers_;
  std::vector<double> sigma_, contrast_, inlier_sigma_, asymmetry_;
  std::vector<Eigen::Vector3f> refs_;
};

}  // namespace vsgrasp::perception
