#pragma once
// The Session's entries (periscope/session.h) as JSON text, for the result store
// (session_entries.h): a calibration (per case or uncalibrated), a shared calibration, an
// optimised design (session_codec.cc), a realisation spread and a replicate search
// (study_codec.cc), every field of the structs. Numbers are written as result.json writes them
// (report/json_number.h: a finite double as the shortest JSON number that reads back to the same
// double, +-infinity as "inf"/"-inf", NaN as null), so Decode(Encode(x)) has x's numbers bit for
// bit (NaN stays NaN) and Encode(Decode(Encode(x))) == Encode(x), byte for byte.
//
// Decoding validates: every field present with its type (an integer field an integer, an enum a
// known value, a matrix its rows x cols numbers); anything else gives nullopt and `*why` a
// sentence naming the first bad field. An Evaluation is stored without its samples (the
// optimiser never keeps them): one that carries samples encodes as text that never decodes.
#include <optional>
#include <string>

#include "pipeline/periscope/calibration.h"
#include "pipeline/periscope/optimise_design.h"
#include "pipeline/periscope/realisation_spread.h"
#include "pipeline/periscope/replicates.h"

namespace smc::periscope {

std::string EncodeCalibration(const CalibrationResult& r);
std::optional<CalibrationResult> DecodeCalibration(const std::string& text, std::string* why);

std::string EncodeSharedCalibration(const SharedCalibrationResult& r);
std::optional<SharedCalibrationResult> DecodeSharedCalibration(const std::string& text,
                                                                          std::string* why);

std::string EncodeOptimisedDesign(const OptimisedDesign& r);
std::optional<OptimisedDesign> DecodeOptimisedDesign(const std::string& text, std::string* why);

std::string EncodeDesignSpread(const DesignSpread& d);
std::optional<DesignSpread> DecodeDesignSpread(const std::string& text, std::string* why);

std::string EncodeReplicateSearch(const ReplicateSearch& r);
std::optional<ReplicateSearch> DecodeReplicateSearch(const std::string& text, std::string* why);

}  // namespace smc::periscope
