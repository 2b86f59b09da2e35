#include "store/fault_vfs.hpp"

#include <sqlite3.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <mutex>

namespace scree::server {

namespace {

// SQLite's VFS registry is process-wide and keeps pointers to these structures for the life of
// the process, so they live in one function-local static (the only way the C API allows).
struct FaultVfsState {
  sqlite3_vfs vfs{};
  sqlite3_vfs* real = nullptr;
  sqlite3_io_methods methods{};
  std::mutex mutex;
  std::string trigger;
};

FaultVfsState& state() {
  static FaultVfsState s;
  return s;
}

struct FaultFile {
  sqlite3_file base;
  sqlite3_file* real;  // the default VFS's file, allocated right after this struct
};

sqlite3_file* real_of(sqlite3_file* f) { return reinterpret_cast<FaultFile*>(f)->real; }

// 0 while writes succeed; else the code a write gets: SQLITE_FULL when the trigger file starts
// with "full" (a full disk), else `io_error`.
int failing(int io_error) {
  FaultVfsState& s = state();
  std::lock_guard lock(s.mutex);
  if (s.trigger.empty()) return 0;
  std::FILE* f = std::fopen(s.trigger.c_str(), "r");
  if (!f) return 0;
  char head[4] = {};
  const bool full = std::fread(head, 1, sizeof head, f) == sizeof head && std::memcmp(head, "full", 4) == 0;
  std::fclose(f);
  return full ? SQLITE_FULL : io_error;
}

int x_close(sqlite3_file* f) { return real_of(f)->pMethods->xClose(real_of(f)); }
int x_read(sqlite3_file* f, void* p, int n, sqlite3_int64 off) {
  return real_of(f)->pMethods->xRead(real_of(f), p, n, off);
}
int x_write(sqlite3_file* f, const void* p, int n, sqlite3_int64 off) {
  if (const int rc = failing(SQLITE_IOERR_WRITE)) return rc;
  return real_of(f)->pMethods->xWrite(real_of(f), p, n, off);
}
int x_truncate(sqlite3_file* f, sqlite3_int64 size) {
  if (const int rc = failing(SQLITE_IOERR_TRUNCATE)) return rc;
  return real_of(f)->pMethods->xTruncate(real_of(f), size);
}
int x_sync(sqlite3_file* f, int flags) { return real_of(f)->pMethods->xSync(real_of(f), flags); }
int x_file_size(sqlite3_file* f, sqlite3_int64* size) { return real_of(f)->pMethods->xFileSize(real_of(f), size); }
int x_lock(sqlite3_file* f, int l) { return real_of(f)->pMethods->xLock(real_of(f), l); }
int x_unlock(sqlite3_file* f, int l) { return real_of(f)->pMethods->xUnlock(real_of(f), l); }
int x_check_reserved(sqlite3_file* f, int* out) { return real_of(f)->pMethods->xCheckReservedLock(real_of(f), out); }
int x_file_control(sqlite3_file* f, int op, void* arg) {
  return real_of(f)->pMethods->xFileControl(real_of(f), op, arg);
}
int x_sector_size(sqlite3_file* f) { return real_of(f)->pMethods->xSectorSize(real_of(f)); }
int x_device_characteristics(sqlite3_file* f) { return real_of(f)->pMethods->xDeviceCharacteristics(real_of(f)); }
int x_shm_map(sqlite3_file* f, int page, int size, int extend, void volatile** p) {
  return real_of(f)->pMethods->xShmMap(real_of(f), page, size, extend, p);
}
int x_shm_lock(sqlite3_file* f, int offset, int n, int flags) {
  return real_of(f)->pMethods->xShmLock(real_of(f), offset, n, flags);
}
void x_shm_barrier(sqlite3_file* f) { real_of(f)->pMethods->xShmBarrier(real_of(f)); }
int x_shm_unmap(sqlite3_file* f, int del) { return real_of(f)->pMethods->xShmUnmap(real_of(f), del); }
int x_fetch(sqlite3_file* f, sqlite3_int64 off, int n, void** p) {
  return real_of(f)->pMethods->xFetch(real_of(f), off, n, p);
}
int x_unfetch(sqlite3_file* f, sqlite3_int64 off, void* p) {
  return real_of(f)->pMethods->xUnfetch(real_of(f), off, p);
}

int x_open(sqlite3_vfs*, sqlite3_filename name, sqlite3_file* file, int flags, int* out_flags) {
  FaultVfsState& s = state();
  auto* ff = reinterpret_cast<FaultFile*>(file);
  ff->real = reinterpret_cast<sqlite3_file*>(ff + 1);
  const int rc = s.real->xOpen(s.real, name, ff->real, flags, out_flags);
  ff->base.pMethods = ff->real->pMethods ? &s.methods : nullptr;
  return rc;
}
int x_delete(sqlite3_vfs*, const char* name, int sync) { return state().real->xDelete(state().real, name, sync); }
int x_access(sqlite3_vfs*, const char* name, int flags, int* out) {
  return state().real->xAccess(state().real, name, flags, out);
}
int x_full_pathname(sqlite3_vfs*, const char* name, int n, char* out) {
  return state().real->xFullPathname(state().real, name, n, out);
}
void* x_dl_open(sqlite3_vfs*, const char* p) { return state().real->xDlOpen(state().real, p); }
void x_dl_error(sqlite3_vfs*, int n, char* msg) { state().real->xDlError(state().real, n, msg); }
void (*x_dl_sym(sqlite3_vfs*, void* h, const char* sym))(void) { return state().real->xDlSym(state().real, h, sym); }
void x_dl_close(sqlite3_vfs*, void* h) { state().real->xDlClose(state().real, h); }
int x_randomness(sqlite3_vfs*, int n, char* out) { return state().real->xRandomness(state().real, n, out); }
int x_sleep(sqlite3_vfs*, int us) { return state().real->xSleep(state().real, us); }
int x_current_time(sqlite3_vfs*, double* t) { return state().real->xCurrentTime(state().real, t); }
int x_get_last_error(sqlite3_vfs*, int n, char* msg) { return state().real->xGetLastError(state().real, n, msg); }
int x_current_time_int64(sqlite3_vfs*, sqlite3_int64* t) { return state().real->xCurrentTimeInt64(state().real, t); }

}  // namespace

const char* register_fault_vfs(const std::string& trigger_path) {
  FaultVfsState& s = state();
  {
    std::lock_guard lock(s.mutex);
    s.trigger = trigger_path;
  }
  if (s.real) return s.vfs.zName;
  s.real = sqlite3_vfs_find(nullptr);
  s.methods = {3,
               x_close,
               x_read,
               x_write,
               x_truncate,
               x_sync,
               x_file_size,
               x_lock,
               x_unlock,
               x_check_reserved,
               x_file_control,
               x_sector_size,
               x_device_characteristics,
               x_shm_map,
               x_shm_lock,
               x_shm_barrier,
               x_shm_unmap,
               x_fetch,
               x_unfetch};
  s.vfs.iVersion = 2;
  s.vfs.szOsFile = static_cast<int>(sizeof(FaultFile)) + s.real->szOsFile;
  s.vfs.mxPathname = s.real->mxPathname;
  s.vfs.zName = "scree-fault";
  s.vfs.xOpen = x_open;
  s.vfs.xDelete = x_delete;
  s.vfs.xAccess = x_access;
  s.vfs.xFullPathname = x_full_pathname;
  s.vfs.xDlOpen = x_dl_open;
  s.vfs.xDlError = x_dl_error;
  s.vfs.xDlSym = x_dl_sym;
  s.vfs.xDlClose = x_dl_close;
  s.vfs.xRandomness = x_randomness;
  s.vfs.xSleep = x_sleep;
  s.vfs.xCurrentTime = x_current_time;
  s.vfs.xGetLastError = x_get_last_error;
  s.vfs.xCurrentTimeInt64 = x_current_time_int64;
  sqlite3_vfs_register(&s.vfs, 0);
  return s.vfs.zName;
}

}  // namespace scree::server
