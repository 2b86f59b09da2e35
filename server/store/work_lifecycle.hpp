#pragma once
// The life cycle shared by every kind of stored work (jobs, calibrations): one state machine
//
//   queued --claim--> running --complete--> succeeded | failed | cancelled
//     |                  |  \--shutdown/crash--> queued (requeue)
//     +--cancel--> cancelled   +--cancel--> cancel_requested, ends cancelled
//
// over tables that share the columns status, idempotency_key, <body>_sha256, created_at,
// updated_at, started_at, finished_at, attempts, cancel_requested, error, revision, owner_key and
// owner_name. Each table says what differs (WorkTable); the transitions are written once here.
// Functions take the Db of a Store::write or Store::read call, so the caller decides the
// transaction.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/work_status.hpp"  // is_final_status
#include "store/db.hpp"

namespace scree::server {

inline constexpr const char* kWorkStatuses[] = {"queued", "running", "succeeded", "failed", "cancelled"};
bool is_work_status(const std::string& s);

// What differs between the tables of stored work. The texts are fixed SQL fragments from this
// program (never request text).
struct WorkTable {
  std::string_view table;        // "jobs"
  std::string_view body_sha256;  // the column holding the SHA-256 of the stored body
  std::string_view claim_reset;  // SET items that reset the progress when a run starts
  std::string_view claim_order;  // ORDER BY of the queued rows: the first is claimed
  // An SQL expression over the row: true when a queued row still runs elsewhere (a Slurm job
  // re-attached after a restart), so that a cancel is requested rather than applied at once.
  std::string_view runs_while_queued;
};

// Who created a row: the API key's SHA-256 (as in the keys file) and its name (e.g. the lab).
// Both empty: created without a key (the server runs open) or before owners were recorded.
struct Owner {
  std::optional<std::string> key_sha256;
  std::optional<std::string> name;
};

// The columns every kind of stored work has, as rows are read.
struct WorkRow {
  std::int64_t id = 0;
  std::string name;
  std::string status;
  std::string created_at, updated_at;
  std::optional<std::string> started_at, finished_at;
  int attempts = 0;
  bool cancel_requested = false;
  std::optional<std::string> error;
  std::int64_t revision = 1;
  std::optional<std::string> owner;  // the creating key's name; nullopt: unknown
};
inline constexpr const char* kWorkRowColumns =
    "id, name, status, created_at, updated_at, started_at, finished_at, attempts, cancel_requested, error, "
    "revision, owner_name";
// Reads kWorkRowColumns of the statement's row.
void read_work_row(const Statement& s, WorkRow& row);

// The owner of row `id` of `table` ("jobs", "calibrations", "experiments"); nullopt when there is
// no such row.
std::optional<Owner> find_owner(Db& db, std::string_view table, std::int64_t id);

// created: a new row; replayed: the Idempotency-Key's row, same body; key_conflict: that row has
// another body; other_owner: that row belongs to another API key (nothing is shown of it).
enum class InsertStatus { created, replayed, key_conflict, other_owner };
struct InsertOutcome {
  InsertStatus status = InsertStatus::created;
  std::int64_t id = 0;
};

// With an Idempotency-Key already used: replayed (same body, same owner), key_conflict or
// other_owner, with that row's id; nullopt when the key is new or absent (the caller inserts).
std::optional<InsertOutcome> find_idempotent(Db& db, const WorkTable& t, const std::optional<std::string>& key,
                                             const std::string& body_sha256, const Owner& owner);

// Marks the first queued row running (attempts + 1, progress reset) and returns its id.
std::optional<std::int64_t> claim_next(Db& db, const WorkTable& t, const std::string& now);

// Final transition of a running row: succeeded, failed or cancelled, or back to queued (shutdown).
// A row whose cancel was requested ends cancelled whatever `status` says. `extra_set` are more
// SET items of the table: in them ?2 is `status`, and `bind_extra` binds their own parameters
// from ?5 on. (SQLite evaluates every SET item on the row as it was, so cancel_requested there
// tells whether the row ends as asked.)
void complete_running(Db& db, const WorkTable& t, std::int64_t id, const std::string& status,
                      const std::optional<std::string>& error, const std::string& now, std::string_view extra_set = {},
                      const std::function<void(Statement&)>& bind_extra = {});

// A queued row is cancelled at once (unless it runs while queued: then, as for a running row, the
// cancel is requested and whoever runs it stops it).
enum class CancelOutcome { not_found, cancelled, cancel_requested, already_final };
struct CancelResult {
  CancelOutcome outcome = CancelOutcome::not_found;
  std::string status;  // the row's status before the call
};
CancelResult request_cancel(Db& db, const WorkTable& t, std::int64_t id, const std::string& now);

// Crash recovery at start: running rows go back to the queue (cancelled if a cancel was pending).
int requeue_running(Db& db, const WorkTable& t, const std::string& now);

// Rows per status; every status is present, 0 when it has no row.
std::map<std::string, std::int64_t> count_by_status(Db& db, const WorkTable& t);

}  // namespace scree::server
