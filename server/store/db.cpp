#include "store/db.hpp"

#include <sqlite3.h>

#include <algorithm>

namespace scree::server {

bool DbError::unavailable() const {
  switch (code_ & 0xff) {
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
    case SQLITE_IOERR:
    case SQLITE_FULL:
    case SQLITE_READONLY:
    case SQLITE_CORRUPT:
    case SQLITE_CANTOPEN:
    case SQLITE_NOTADB:
    case SQLITE_PROTOCOL:
      return true;
    default:
      return false;
  }
}

void check_sqlite(sqlite3* db, int rc, std::string_view what) {
  if (rc == SQLITE_OK || rc == SQLITE_ROW || rc == SQLITE_DONE) return;
  const int code = db ? sqlite3_extended_errcode(db) : rc;
  std::string message(what);
  message += ": ";
  message += db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
  throw DbError(code ? code : rc, message);
}

Statement::Statement(sqlite3* db, std::string_view sql) : db_(db) {
  const int rc = sqlite3_prepare_v2(db, sql.data(), static_cast<int>(sql.size()), &stmt_, nullptr);
  check_sqlite(db, rc, "prepare");
}

Statement::Statement(sqlite3* db, CachedStatement& cached) : db_(db), stmt_(cached.stmt), cached_(&cached) {
  cached.in_use = true;
}

Statement::~Statement() {
  if (cached_) {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
    cached_->in_use = false;
  } else if (stmt_) {
    sqlite3_finalize(stmt_);
  }
}

Statement::Statement(Statement&& other) noexcept
    : db_(other.db_), stmt_(other.stmt_), cached_(other.cached_), own_columns_(std::move(other.own_columns_)) {
  other.stmt_ = nullptr;
  other.cached_ = nullptr;
}

int Statement::index(std::string_view column) const {
  auto& columns = cached_ ? cached_->columns : own_columns_;
  if (columns.empty()) {
    const int n = sqlite3_column_count(stmt_);
    for (int i = 0; i < n; ++i) columns.emplace_back(sqlite3_column_name(stmt_, i), i);
  }
  const auto it = std::find_if(columns.begin(), columns.end(), [&](const auto& c) { return c.first == column; });
  if (it == columns.end()) throw std::logic_error("no column '" + std::string(column) + "' in: " + sqlite3_sql(stmt_));
  return it->second;
}

Statement& Statement::bind(int index, std::int64_t value) {
  check_sqlite(db_, sqlite3_bind_int64(stmt_, index, value), "bind");
  return *this;
}
Statement& Statement::bind(int index, double value) {
  check_sqlite(db_, sqlite3_bind_double(stmt_, index, value), "bind");
  return *this;
}
Statement& Statement::bind(int index, std::string_view value) {
  check_sqlite(db_, sqlite3_bind_text64(stmt_, index, value.data(), value.size(), SQLITE_TRANSIENT, SQLITE_UTF8),
               "bind");
  return *this;
}
Statement& Statement::bind_null(int index) {
  check_sqlite(db_, sqlite3_bind_null(stmt_, index), "bind");
  return *this;
}
Statement& Statement::bind(int index, const std::optional<double>& value) {
  return value ? bind(index, *value) : bind_null(index);
}
Statement& Statement::bind(int index, const std::optional<std::string>& value) {
  return value ? bind(index, std::string_view(*value)) : bind_null(index);
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  check_sqlite(db_, rc, "step");
  return false;
}

void Statement::run() {
  while (step()) {
  }
}

void Statement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

bool Statement::is_null(int column) const { return sqlite3_column_type(stmt_, column) == SQLITE_NULL; }
std::int64_t Statement::int64(int column) const { return sqlite3_column_int64(stmt_, column); }
double Statement::real(int column) const { return sqlite3_column_double(stmt_, column); }
std::optional<double> Statement::opt_real(int column) const {
  if (is_null(column)) return std::nullopt;
  return real(column);
}
std::string Statement::text(int column) const {
  const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, column));
  if (!p) return {};
  return std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(stmt_, column)));
}
std::optional<std::string> Statement::opt_text(int column) const {
  if (is_null(column)) return std::nullopt;
  return text(column);
}

Db::Db(const std::string& path, bool read_only, const char* vfs) {
  const int flags =
      (read_only ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE)) | SQLITE_OPEN_NOMUTEX;
  const int rc = sqlite3_open_v2(path.c_str(), &db_, flags, vfs);
  if (rc != SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    db_ = nullptr;
    throw DbError(rc, "open " + path + ": " + message);
  }
  sqlite3_extended_result_codes(db_, 1);
  sqlite3_busy_timeout(db_, 5000);  // ms: waits for another connection's lock before SQLITE_BUSY
}

Db::~Db() {
  for (auto& [sql, cached] : cache_) sqlite3_finalize(cached->stmt);
  if (db_) sqlite3_close_v2(db_);
}

Statement Db::prepare(std::string_view sql) {
  if (const auto it = cache_.find(sql); it != cache_.end()) {
    if (!it->second->in_use) return Statement(db_, *it->second);
    return Statement(db_, sql);  // the same text is in use further up (a nested query)
  }
  if (cache_.size() >= kMaxCachedStatements) return Statement(db_, sql);
  auto cached = std::make_unique<CachedStatement>();
  check_sqlite(db_, sqlite3_prepare_v2(db_, sql.data(), static_cast<int>(sql.size()), &cached->stmt, nullptr),
               "prepare");
  CachedStatement& slot = *cache_.emplace(std::string(sql), std::move(cached)).first->second;
  return Statement(db_, slot);
}

void Db::exec_script(std::string_view sql) {
  const char* p = sql.data();
  const char* end = sql.data() + sql.size();
  while (p < end) {
    sqlite3_stmt* stmt = nullptr;
    const char* tail = nullptr;
    check_sqlite(db_, sqlite3_prepare_v2(db_, p, static_cast<int>(end - p), &stmt, &tail), "prepare script");
    if (stmt) {
      int rc;
      while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) {
      }
      sqlite3_finalize(stmt);
      check_sqlite(db_, rc, "script");
    }
    if (tail == p) break;
    p = tail;
  }
}

std::int64_t Db::last_insert_rowid() const { return sqlite3_last_insert_rowid(db_); }
int Db::changes() const { return sqlite3_changes(db_); }

Transaction::Transaction(Db& db, bool immediate) : db_(db) {
  db_.prepare(immediate ? "BEGIN IMMEDIATE" : "BEGIN").run();
}

Transaction::~Transaction() {
  if (!open_) return;
  try {
    db_.prepare("ROLLBACK").run();
  } catch (const DbError&) {
    // After an I/O error SQLite may already have rolled back; nothing more to do.
  }
}

void Transaction::commit() {
  db_.prepare("COMMIT").run();
  open_ = false;
}

}  // namespace scree::server
