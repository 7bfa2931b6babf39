// The Session's study entries as JSON text (session_codec.h): a realisation spread (DesignSpread,
// realisation_spread.h) and one replicate search (ReplicateSearch, replicates.h), every field.
// Numbers as the other entries write them (codec_fields.h): Decode(Encode(x)) has x's numbers
// bit for bit, NaN stays NaN. Decoding validates the types and the shape (as many statuses as
// members, a failed count among them, a spread's n among the members).
#include <cstdint>

#include "pipeline/periscope/codec_fields.h"
#include "pipeline/periscope/session_codec.h"

namespace smc::periscope {
// A named namespace, not an anonymous one: the sources may be compiled in unity batches
// with session_codec.cc.
namespace study_codec {

using namespace codec_fields;

#if defined(__x86_64__) && defined(__GLIBCXX__)
// As in session_codec.cc: a field added to one of these must be added here too.
static_assert(sizeof(DesignSpread) == 224, "DesignSpread changed: extend study_codec.cc");
static_assert(sizeof(Spread) == 56, "Spread changed: extend study_codec.cc");
static_assert(sizeof(ReplicateSearch) == 128, "ReplicateSearch changed: extend study_codec.cc");
#endif

// A Spread as [n, mean, sd, min, p10, p90, max] (n an integer).
Json SpreadJson(const Spread& s) {
  Json a = Numbers({s.mean, s.sd, s.min, s.p10, s.p90, s.max});
  a.insert(a.begin(), s.n);
  return a;
}
Spread SpreadOf(const Json& o, const char* name) {
  const Json& j = Array(o, name);
  if (j.size() != 7 || !j[0].is_number_integer() || j[0].get<long long>() < 0)
    throw BadField(std::string(name) + " is not a count and six numbers");
  const std::vector<double> v = NumbersOf(Json(j.begin() + 1, j.end()), name);
  Spread s;
  s.n = int(j[0].get<long long>());
  s.mean = v[0];
  s.sd = v[1];
  s.min = v[2];
  s.p10 = v[3];
  s.p90 = v[4];
  s.max = v[5];
  return s;
}

Json DesignSpreadJson(const DesignSpread& d) {
  Json members = Json::array();
  for (const ErrorMetrics& m : d.members) members.push_back(MetricsJson(m));
  return {{"members", members},
          {"status", d.status},
          {"failed", d.failed},
          {"mean_depth_ft", SpreadJson(d.mean_depth_ft)},
          {"rms_error_ft", SpreadJson(d.rms_error_ft)},
          {"max_error_ft", SpreadJson(d.max_error_ft)}};
}
DesignSpread DesignSpreadOf(const Json& j) {
  DesignSpread d;
  for (const Json& m : Array(j, "members")) {
    const std::vector<double> v = m.is_array() ? NumbersOf(m, "members") : std::vector<double>{};
    if (v.size() != 3) throw BadField("members holds something that is not three numbers");
    d.members.push_back({v[0], v[1], v[2]});
  }
  for (const Json& s : Array(j, "status")) {
    if (!s.is_string()) throw BadField("status holds something that is not a string");
    d.status.push_back(s.get<std::string>());
  }
  d.failed = int(Int(j, "failed"));
  d.mean_depth_ft = SpreadOf(j, "mean_depth_ft");
  d.rms_error_ft = SpreadOf(j, "rms_error_ft");
  d.max_error_ft = SpreadOf(j, "max_error_ft");
  const long long members = static_cast<long long>(d.members.size());
  if (static_cast<long long>(d.status.size()) != members)
    throw BadField("status: not one per member");
  if (d.failed < 0 || d.failed > members) throw BadField("failed is not a count of the members");
  for (const Spread* s : {&d.mean_depth_ft, &d.rms_error_ft, &d.max_error_ft})
    if (s->n > members) throw BadField("a spread summarises more values than there are members");
  return d;
}

Json SearchJson(const ReplicateSearch& r) {
  return {{"protocol", int(r.protocol)},
          {"replicate", r.replicate},
          {"stream_seed", r.stream_seed},
          {"ok", r.ok},
          {"rms_ft", Numbers({r.first_draw_rms_ft, r.best_seen_rms_ft})},
          {"ratio", report::JsonNumber(r.ratio)},
          {"scaled_distance", report::JsonNumber(r.scaled_distance)},
          {"evaluations", r.evaluations},
          {"best_seen_index", r.best_seen_index},
          {"best_seen_seed", r.best_seen_seed},
          {"best_seen_x", Numbers(r.best_seen_x)},
          {"status", r.status}};
}
ReplicateSearch SearchOf(const Json& j) {
  ReplicateSearch r;
  r.protocol = Enum<SeaPerEvaluation>(j, "protocol", 2);
  r.replicate = int(Int(j, "replicate"));
  r.stream_seed = Unsigned(j, "stream_seed");
  r.ok = Bool(j, "ok");
  const std::vector<double> rms = NumVec(j, "rms_ft");
  if (rms.size() != 2) throw BadField("rms_ft is not two numbers");
  r.first_draw_rms_ft = rms[0];
  r.best_seen_rms_ft = rms[1];
  r.ratio = Num(j, "ratio");
  r.scaled_distance = Num(j, "scaled_distance");
  r.evaluations = int(Int(j, "evaluations"));
  r.best_seen_index = int(Int(j, "best_seen_index"));
  r.best_seen_seed = Unsigned(j, "best_seen_seed");
  r.best_seen_x = NumVec(j, "best_seen_x");
  r.status = Text(j, "status");
  if (r.replicate < 0 || r.evaluations < 0) throw BadField("replicate or evaluations is negative");
  if (r.best_seen_index < -1 || r.best_seen_index >= r.evaluations)
    throw BadField("best_seen_index is not one of the search's evaluations");
  return r;
}

}  // namespace study_codec

std::string EncodeDesignSpread(const DesignSpread& d) {
  return study_codec::DesignSpreadJson(d).dump();
}
std::optional<DesignSpread> DecodeDesignSpread(const std::string& text,
                                                          std::string* why) {
  return codec_fields::Decode<DesignSpread>(text, why, study_codec::DesignSpreadOf);
}

std::string EncodeReplicateSearch(const ReplicateSearch& r) {
  return study_codec::SearchJson(r).dump();
}
std::optional<ReplicateSearch> DecodeReplicateSearch(const std::string& text,
                                                                std::string* why) {
  return codec_fields::Decode<ReplicateSearch>(text, why, study_codec::SearchOf);
}

}  // namespace smc::periscope
