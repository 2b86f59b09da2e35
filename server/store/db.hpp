#pragma once
// A thin RAII wrapper over the SQLite C API: a connection (Db), prepared statements (Statement)
// and BEGIN IMMEDIATE transactions (Transaction). Values always go through bind(); SQL text is
// fixed at the call site. Failures throw DbError with SQLite's (extended) result code. Each
// connection keeps the statements it prepared for reuse (parsing and planning a query costs
// more than running it on an index), with their column names.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace scree::server {

class DbError : public std::runtime_error {
 public:
  DbError(int code, const std::string& message) : std::runtime_error(message), code_(code) {}
  int code() const { return code_; }
  // True for conditions where the store cannot serve now (busy, I/O error, disk full, read-only,
  // corrupt): the API answers 503 for these.
  bool unavailable() const;

 private:
  int code_;
};

// A prepared statement its connection keeps for the next use of the same SQL text.
struct CachedStatement {
  sqlite3_stmt* stmt = nullptr;
  std::vector<std::pair<std::string, int>> columns;  // name -> index, filled on first use
  bool in_use = false;
};

class Statement {
 public:
  // Prepared for this use only (finalized when destroyed).
  Statement(sqlite3* db, std::string_view sql);
  // Borrows a cached statement (reset and handed back when destroyed).
  Statement(sqlite3* db, CachedStatement& cached);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement(Statement&& other) noexcept;
  Statement& operator=(Statement&&) = delete;

  // Parameters are 1-based, as in SQLite.
  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, int value) { return bind(index, static_cast<std::int64_t>(value)); }
  Statement& bind(int index, double value);
  Statement& bind(int index, std::string_view value);
  Statement& bind(int index, const char* value) { return bind(index, std::string_view(value)); }
  Statement& bind(int index, const std::string& value) { return bind(index, std::string_view(value)); }
  Statement& bind_null(int index);
  Statement& bind(int index, const std::optional<double>& value);
  Statement& bind(int index, const std::optional<std::string>& value);

  // Advances; true while a row is available.
  bool step();
  // Steps to completion (for statements without rows).
  void run();
  // read(*this) of every remaining row, in order.
  template <class Read>
  auto rows(Read read) -> std::vector<decltype(read(*this))> {
    std::vector<decltype(read(*this))> out;
    while (step()) out.push_back(read(*this));
    return out;
  }
  void reset();

  // Columns by result name (the column's name, or its AS alias): a new column in a SELECT
  // cannot shift the others. The names are mapped to indexes once per prepared statement; an
  // unknown name is a programming error (std::logic_error).
  bool is_null(std::string_view column) const { return is_null(index(column)); }
  std::int64_t int64(std::string_view column) const { return int64(index(column)); }
  double real(std::string_view column) const { return real(index(column)); }
  std::optional<double> opt_real(std::string_view column) const { return opt_real(index(column)); }
  std::string text(std::string_view column) const { return text(index(column)); }
  std::optional<std::string> opt_text(std::string_view column) const { return opt_text(index(column)); }
  // A literal column name is a const char*: without these it would not pick the overloads above.
  bool is_null(const char* column) const { return is_null(std::string_view(column)); }
  std::int64_t int64(const char* column) const { return int64(std::string_view(column)); }
  double real(const char* column) const { return real(std::string_view(column)); }
  std::optional<double> opt_real(const char* column) const { return opt_real(std::string_view(column)); }
  std::string text(const char* column) const { return text(std::string_view(column)); }
  std::optional<std::string> opt_text(const char* column) const { return opt_text(std::string_view(column)); }

  // By position, for single-column queries (count(*), PRAGMA) where no name is worth giving.
  bool is_null(int column) const;
  std::int64_t int64(int column) const;
  double real(int column) const;
  std::optional<double> opt_real(int column) const;
  std::string text(int column) const;
  std::optional<std::string> opt_text(int column) const;

 private:
  int index(std::string_view column) const;

  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
  CachedStatement* cached_ = nullptr;                             // set when borrowed
  mutable std::vector<std::pair<std::string, int>> own_columns_;  // when not borrowed
};

class Db {
 public:
  // Opens (creating if needed) the database; `vfs` selects a registered VFS (nullptr: default).
  Db(const std::string& path, bool read_only, const char* vfs = nullptr);
  ~Db();
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;

  // The connection's cached statement for this SQL text when it has one free (up to
  // kMaxCachedStatements texts are kept), else a new one.
  Statement prepare(std::string_view sql);
  // Runs each statement of a fixed script (DDL, PRAGMAs), one prepared statement at a time.
  void exec_script(std::string_view sql);
  std::int64_t last_insert_rowid() const;
  int changes() const;
  sqlite3* handle() { return db_; }

  static constexpr std::size_t kMaxCachedStatements = 128;

 private:
  sqlite3* db_ = nullptr;
  std::map<std::string, std::unique_ptr<CachedStatement>, std::less<>> cache_;
};

// BEGIN IMMEDIATE (or deferred, for readers) ... COMMIT; rolls back when destroyed uncommitted.
class Transaction {
 public:
  explicit Transaction(Db& db, bool immediate = true);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit();

 private:
  Db& db_;
  bool open_ = true;
};

// Throws DbError for a result code other than SQLITE_OK/ROW/DONE.
void check_sqlite(sqlite3* db, int rc, std::string_view what);

}  // namespace scree::server
