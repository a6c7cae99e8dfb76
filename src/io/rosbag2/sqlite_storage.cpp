// A rosbag2 SQLite3 file (.db3): tables topics(id, name, type, serialization_format, ...) and
// messages(id, topic_id, timestamp, data). Opened read-only and immutable, so reading never
// writes a journal next to the user's bag, unless a write-ahead log beside it still holds
// messages (a recorder stopped before its checkpoint): then read-only, so SQLite reads the log.
#include <sqlite3.h>

#include <cctype>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "storage.hpp"
#include "uavtrack/core/error.hpp"

namespace uavtrack::detail {
namespace fs = std::filesystem;
namespace {

/// A file: URI for sqlite3_open_v2 (percent-encoding what a URI path cannot hold).
std::string file_uri(const fs::path& path) {
  std::string uri = "file:";
  for (const unsigned char c : fs::absolute(path).string()) {
    if (std::isalnum(c) || std::strchr("/-_.~", c)) {
      uri += static_cast<char>(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      uri += hex;
    }
  }
  const fs::path wal = path.string() + "-wal";
  std::error_code ec;
  const bool pending_log = fs::exists(wal, ec) && fs::file_size(wal, ec) > 0;
  return uri + (pending_log ? "?mode=ro" : "?mode=ro&immutable=1");
}

class Statement {
 public:
  Statement(sqlite3* db, const char* sql, const fs::path& path, const char* where) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK)
      throw InputError(path, where, sqlite3_errmsg(db));
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  sqlite3_stmt* get() const { return stmt_; }

 private:
  sqlite3_stmt* stmt_ = nullptr;
};

std::string text(sqlite3_stmt* s, int column) {
  const unsigned char* t = sqlite3_column_text(s, column);
  return t ? reinterpret_cast<const char*>(t) : "";
}

class SqliteStorage final : public Ros2Storage {
 public:
  explicit SqliteStorage(const fs::path& path) : path_(path) {
    char magic[16] = {};
    std::ifstream(path, std::ios::binary).read(magic, sizeof magic);
    if (std::memcmp(magic, "SQLite format 3", 16) != 0)
      throw InputError(path_, "header", "not an SQLite 3 database");
    if (sqlite3_open_v2(file_uri(path).c_str(), &db_, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI,
                        nullptr) != SQLITE_OK) {
      const std::string what = db_ ? sqlite3_errmsg(db_) : "cannot open";
      sqlite3_close(db_);
      throw InputError(path_, "open", what);
    }
    try {
      read_topics();
    } catch (...) {
      sqlite3_close(db_);
      throw;
    }
  }
  ~SqliteStorage() override { sqlite3_close(db_); }

  const fs::path& path() const override { return path_; }
  const char* format() const override { return "sqlite3"; }
  const std::map<std::string, Ros2Topic>& topics() const override { return topics_; }

  void for_each_message(const std::set<std::string>& wanted,
                        const Ros2MessageFn& f) const override {
    const Statement s(db_, "SELECT id, topic_id, data FROM messages ORDER BY timestamp, id", path_,
                      "messages table");
    std::int64_t last_id = 0;
    int rc;
    while ((rc = sqlite3_step(s.get())) == SQLITE_ROW) {
      last_id = sqlite3_column_int64(s.get(), 0);
      const auto topic = names_.find(sqlite3_column_int64(s.get(), 1));
      if (topic == names_.end() || !wanted.count(topic->second)) continue;
      const auto* data = static_cast<const std::uint8_t*>(sqlite3_column_blob(s.get(), 2));
      const auto size = static_cast<std::size_t>(sqlite3_column_bytes(s.get(), 2));
      f(topic->second, {data, size},
        "message id " + std::to_string(last_id) + " on " + topic->second);
    }
    if (rc != SQLITE_DONE)
      throw InputError(path_, "messages after id " + std::to_string(last_id), sqlite3_errmsg(db_));
  }

 private:
  fs::path path_;
  sqlite3* db_ = nullptr;
  std::map<std::string, Ros2Topic> topics_;
  std::map<std::int64_t, std::string> names_;  // topic id -> name

  void read_topics() {
    const Statement s(db_, "SELECT id, name, type, serialization_format FROM topics", path_,
                      "topics table");
    int rc;
    while ((rc = sqlite3_step(s.get())) == SQLITE_ROW) {
      const std::string name = text(s.get(), 1);
      names_[sqlite3_column_int64(s.get(), 0)] = name;
      Ros2Topic& t = topics_[name];
      t.type = text(s.get(), 2);
      t.message_encoding = text(s.get(), 3);
    }
    if (rc != SQLITE_DONE) throw InputError(path_, "topics table", sqlite3_errmsg(db_));
  }
};

}  // namespace

std::unique_ptr<Ros2Storage> open_sqlite(const fs::path& path) {
  return std::make_unique<SqliteStorage>(path);
}

}  // namespace uavtrack::detail
