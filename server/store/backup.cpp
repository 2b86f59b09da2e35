#include "store/backup.hpp"

#include <sqlite3.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "store/db.hpp"

namespace scree::server {

namespace {

// Owns a sqlite3_backup handle (RAII); finish() reports the final status.
class BackupHandle {
 public:
  BackupHandle(Db& to, Db& from) : to_(to), handle_(sqlite3_backup_init(to.handle(), "main", from.handle(), "main")) {
    if (!handle_)
      throw DbError(sqlite3_extended_errcode(to.handle()), std::string("backup: ") + sqlite3_errmsg(to.handle()));
  }
  ~BackupHandle() {
    if (handle_) sqlite3_backup_finish(handle_);
  }
  BackupHandle(const BackupHandle&) = delete;
  BackupHandle& operator=(const BackupHandle&) = delete;

  // Copies everything, a few pages at a time so the server's writer is never held up for long;
  // BUSY/LOCKED (the writer holds the lock) are waited out.
  int copy_all() {
    constexpr int kPagesPerStep = 256;
    for (;;) {
      const int rc = sqlite3_backup_step(handle_, kPagesPerStep);
      if (rc == SQLITE_DONE) break;
      if (rc == SQLITE_OK) continue;
      if (rc == SQLITE_BUSY || rc == SQLITE_LOCKED) {
        sqlite3_sleep(20);  // ms
        continue;
      }
      throw DbError(rc, std::string("backup step: ") + sqlite3_errstr(rc));
    }
    const int pages = sqlite3_backup_pagecount(handle_);
    const int rc = sqlite3_backup_finish(handle_);
    handle_ = nullptr;
    if (rc != SQLITE_OK) throw DbError(rc, std::string("backup: ") + sqlite3_errmsg(to_.handle()));
    return pages;
  }

 private:
  Db& to_;
  sqlite3_backup* handle_;
};

long long single_integer(Db& db, const char* sql) {
  Statement s = db.prepare(sql);
  s.step();
  return s.int64(0);
}

}  // namespace

BackupReport backup_database(const std::string& source_path, const std::string& out_path) {
  if (!std::filesystem::exists(source_path)) throw std::runtime_error("no database at " + source_path);
  const std::string partial = out_path + ".partial";
  std::remove(partial.c_str());
  BackupReport report;
  {
    Db source(source_path, true);
    Db copy(partial, false);
    BackupHandle backup(copy, source);
    report.pages = backup.copy_all();
    Statement check = copy.prepare("PRAGMA integrity_check");
    check.step();
    const std::string verdict = check.text(0);
    if (verdict != "ok") throw DbError(SQLITE_CORRUPT, "the copy fails PRAGMA integrity_check: " + verdict);
    report.schema_version = static_cast<int>(single_integer(copy, "PRAGMA user_version"));
    report.jobs = single_integer(copy, "SELECT count(*) FROM jobs");
    // A standalone file: the copy keeps the source's WAL mode flag, but all its pages are in
    // the main file once the connection closes.
  }
  std::error_code ec;
  std::filesystem::rename(partial, out_path, ec);
  if (ec) throw std::runtime_error("cannot rename " + partial + " to " + out_path + ": " + ec.message());
  return report;
}

int run_backup_command(int argc, const char* const* argv) {
  std::string db, out;
  for (int i = 2; i < argc; ++i) {
    const std::string flag = argv[i];
    if ((flag == "--db" || flag == "--out") && i + 1 < argc) {
      (flag == "--db" ? db : out) = argv[++i];
    } else {
      std::cerr << "scree-server backup: unexpected '" << flag << "'\n"
                << "usage: scree-server backup --db PATH --out FILE\n";
      return 2;
    }
  }
  if (db.empty() || out.empty()) {
    std::cerr << "usage: scree-server backup --db PATH --out FILE\n";
    return 2;
  }
  try {
    const BackupReport r = backup_database(db, out);
    std::cout << "backed up " << db << " to " << out << ": " << r.pages << " pages, schema version " << r.schema_version
              << ", " << r.jobs << " jobs; integrity ok\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "scree-server backup: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace scree::server
