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

namespace smc::runner {

std::string EncodeCalibration(const periscope::CalibrationResult& r);
std::optional<periscope::CalibrationResult> DecodeCalibration(const std::string& text, std::string* why);

std::string EncodeSharedCalibration(const periscope::SharedCalibrationResult& r);
std::optional<periscope::SharedCalibrationResult> DecodeSharedCalibration(const std::string& text,
                                                                          std::string* why);

std::string EncodeOptimisedDesign(const periscope::OptimisedDesign& r);
std::optional<periscope::OptimisedDesign> DecodeOptimisedDesign(const std::string& text, std::string* why);

std::string EncodeDesignSpread(const periscope::DesignSpread& d);
std::optional<periscope::DesignSpread> DecodeDesignSpread(const std::string& text, std::string* why);

std::string EncodeReplicateSearch(const periscope::ReplicateSearch& r);
std::optional<periscope::ReplicateSearch> DecodeReplicateSearch(const std::string& text, std::string* why);

}  // namespace smc::runner
