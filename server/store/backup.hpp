#pragma once
// A consistent copy of a live Scree database, safe while scree-server runs and writes: SQLite's
// online backup API (https://www.sqlite.org/backup.html) copies pages in small steps and restarts
// when a writer changes the source mid-copy. The copy is written to FILE.partial, checked with
// PRAGMA integrity_check, then renamed to FILE, so FILE is either absent or a whole database.
#include <string>

namespace scree::server {

struct BackupReport {
  int pages = 0;           // pages copied
  int schema_version = 0;  // PRAGMA user_version of the copy
  long long jobs = 0;      // rows in the jobs table of the copy
};

// Throws DbError (SQLite failure, failed integrity check) or std::runtime_error (rename).
BackupReport backup_database(const std::string& source_path, const std::string& out_path);

// `scree-server backup --db PATH --out FILE`: returns the process exit code (0, 2 usage, 1 failure).
int run_backup_command(int argc, const char* const* argv);

}  // namespace scree::server
