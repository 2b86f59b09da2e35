#pragma once
// The identity of a simulation for the calibration cache: the SHA-256 of the canonical job spec
// (every default written out, seed included) without its name and tags, which do not change the
// run. Two jobs with the same spec_hash compute the same deposit.
#include <string>

#include <nlohmann/json.hpp>

#include "store/db.hpp"

namespace scree::server {

std::string spec_hash(const nlohmann::json& canonical_spec);

// Jobs stored before schema version 3 have no spec_hash: computes it from their spec. Returns how
// many rows were filled in.
int backfill_spec_hashes(Db& db);

}  // namespace scree::server
