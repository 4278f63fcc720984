#pragma once
// The schema migrations of the study database, in order: migration i (1-based) takes the
// database from user_version i-1 to i. Only append to this list; never edit a released step.
// study/SCHEMA.md describes the resulting tables.
#include <string>
#include <vector>

namespace skjump::study {

// The SQL of every migration, index 0 = migration 1.
const std::vector<std::string>& SchemaMigrations();

}  // namespace skjump::study
