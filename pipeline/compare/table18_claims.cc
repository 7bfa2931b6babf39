// The chapter's claims about Tables 15-18 (table18_claims.h).
#include "pipeline/compare/table18_claims.h"

#include <cmath>

#include "pipeline/compare/cells.h"

namespace smc::compare {
namespace {

// The case in sea state `sea_state` and heading `heading`, -1 when none.
int IndexOf(const std::vector<SeaCase>& cases, int sea_state, Heading heading) {
  for (std::size_t c = 0; c < cases.size(); ++c)
    if (cases[c].sea_state == sea_state && cases[c].heading == heading) return static_cast<int>(c);
  return -1;
}

// "RMS(a) < RMS(b)" for one row between two cases, on every side.
Claim RowBelow(ClaimKind kind, const std::string& what, const std::string& where,
               const std::vector<SchemeResult>& row, int a, int b) {
  return {what, where, Below(row[a].published_rms_ft, row[b].published_rms_ft),
          Below(row[a].rms_ft, row[b].rms_ft),
          Below(row[a].realisations_rms_ft, row[b].realisations_rms_ft), true, kind};
}

void FullStateBelowSlidingMode(const Table18Results& r, std::vector<Claim>& out) {
  for (std::size_t c = 0; c < r.cases.size(); ++c)
    for (const VariantRows& v : r.variants) {
      const SchemeResult &f = v.full_state[c], &m = v.sliding_mode[c];
      out.push_back({"full state below sliding mode (" + v.name + ")", r.cases[c].name,
                     Below(f.published_rms_ft, m.published_rms_ft), Below(f.rms_ft, m.rms_ft),
                     Below(f.realisations_rms_ft, m.realisations_rms_ft), true,
                     ClaimKind::kFullStateBelowSlidingMode});
    }
}

void SeasHarder(const std::vector<SeaCase>& cases, const std::string& label,
                const std::vector<SchemeResult>& row, std::vector<Claim>& out) {
  for (const int ss : {3, 4}) {
    const int h = IndexOf(cases, ss, Heading::kHead), b = IndexOf(cases, ss, Heading::kBeam);
    if (h >= 0 && b >= 0)
      out.push_back(RowBelow(ClaimKind::kBeamHarderThanHead, "beam seas harder than head (" + label + ")", "ss" + std::to_string(ss), row, h, b));
  }
  for (const Heading hd : {Heading::kHead, Heading::kBeam}) {
    const int a = IndexOf(cases, 3, hd), b = IndexOf(cases, 4, hd);
    if (a >= 0 && b >= 0)
      out.push_back(RowBelow(ClaimKind::kSeaState4HarderThan3, "sea state 4 harder than 3 (" + label + ")",
                             ToString(hd), row, a, b));
  }
}

// Optimisation lowers the RMS: printed in Tables 15-17; paired over the realisations.
Claim Lowers(const std::string& label, const std::string& where, const SchemeResult& s) {
  Claim c{"optimisation lowers the RMS error (" + label + ")", where, std::nullopt,
          Below(s.rms_ft, s.initial_rms_ft), std::nullopt, true, ClaimKind::kOptimisationLowers};
  if (s.published_initial_rms_ft && s.published_optimised_rms_ft)
    c.thesis = *s.published_optimised_rms_ft < *s.published_initial_rms_ft;
  if (s.realisations_paired_ratio) c.over_realisations = *s.realisations_paired_ratio < 1.0;
  return c;
}

void MeanDepthRemoved(const Table18Results& r, const VariantRows& v, std::vector<Claim>& out) {
  const double tol = r.mean_depth_tolerance_ft;
  auto removed = [&](std::optional<double> z) -> std::optional<bool> {
    if (!z) return std::nullopt;
    return std::abs(*z - v.z_cmd_ft) <= tol;
  };
  for (std::size_t c = 0; c < r.cases.size(); ++c) {
    const SchemeResult& s = v.sliding_mode[c];
    out.push_back({"mean depth error removed, abs(mean - command) <= " + FormatNumber(tol, 2) +
                       " ft (" + v.sliding_mode_label + ")",
                   r.cases[c].name, removed(s.published_mean_depth_ft), removed(s.mean_depth_ft),
                   removed(s.realisations_mean_depth_ft), true, ClaimKind::kMeanDepthRemoved});
  }
}

}  // namespace

const char* ToString(Heading heading) { return heading == Heading::kHead ? "head" : "beam"; }

std::vector<Claim> Table18Claims(const Table18Results& r) {
  std::vector<Claim> out;
  FullStateBelowSlidingMode(r, out);
  for (const VariantRows& v : r.variants) {
    SeasHarder(r.cases, v.full_state_label, v.full_state, out);
    SeasHarder(r.cases, v.sliding_mode_label, v.sliding_mode, out);
  }
  for (const VariantRows& v : r.variants)
    for (std::size_t c = 0; c < r.cases.size(); ++c)
      out.push_back(Lowers(v.sliding_mode_label, r.cases[c].name, v.sliding_mode[c]));
  // The full-state rows print no initial RMS: whether their optimisation helped is only a
  // check of the pipeline itself.
  for (const VariantRows& v : r.variants)
    for (std::size_t c = 0; c < r.cases.size(); ++c) {
      Claim self = Lowers(v.full_state_label + ", rebuilt", r.cases[c].name, v.full_state[c]);
      self.thesis.reset();
      self.over_realisations.reset();
      self.counted = false;
      out.push_back(self);
    }
  for (const VariantRows& v : r.variants)
    if (v.claims_mean_depth) MeanDepthRemoved(r, v, out);
  return out;
}

}  // namespace smc::compare
