// rosbag2 SQLite files whose schema is hostile, by structure: the input's bytes choose how topics
// and messages are made (tables as rosbag2 makes them, views over endless recursive CTEs,
// generated columns, virtual tables, WITHOUT ROWID, triggers, values of the wrong types) and the
// rows (CustomMsg CDR written by walking the built-in definition); the file is then imported.
// Nothing may appear beside the file, and no input may run or allocate past scripts/fuzz's
// per-input limits.
#include <sqlite3.h>

#include "fuzz_support.hpp"
#include "msg_tree.hpp"
#include "ros2_msg.hpp"

namespace {

using uavtrack::fuzz::Choices;

const char* const kTopics[] = {
    "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL,"
    " serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL);"
    "INSERT INTO topics VALUES (1, '/livox/lidar', 'livox_ros_driver2/msg/CustomMsg', 'cdr', '');",
    "CREATE VIEW topics AS WITH RECURSIVE r(i) AS (SELECT 1 UNION ALL SELECT i + 1 FROM r)"
    " SELECT i AS id, '/livox/lidar' AS name, 'livox_ros_driver2/msg/CustomMsg' AS type,"
    " 'cdr' AS serialization_format FROM r;",
    "CREATE TABLE topics(id, name, type, serialization_format);"
    "INSERT INTO topics VALUES ('1', x'2f6c69646172', 7, NULL);",
    "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT, type TEXT);"
    "INSERT INTO topics VALUES (1, '/livox/lidar', 'livox_ros_driver2/msg/CustomMsg');",
};

// How messages is made; rows go in with INSERT where it takes them.
const char* const kMessages[] = {
    "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, timestamp INTEGER"
    " NOT NULL, data BLOB NOT NULL); CREATE INDEX timestamp_idx ON messages (timestamp ASC);",
    "CREATE VIEW messages AS WITH RECURSIVE r(i) AS (SELECT 1 UNION ALL SELECT i + 1 FROM r)"
    " SELECT i AS id, 1 AS topic_id, i AS timestamp, zeroblob(999000000) AS data FROM r;",
    "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER, timestamp INTEGER,"
    " raw BLOB, data BLOB AS (zeroblob(999000000)));",
    "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id BLOB, timestamp TEXT, data INTEGER);",
    "CREATE VIRTUAL TABLE messages USING fts5(id, topic_id, timestamp, data);",
    "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id TEXT, timestamp BLOB, data TEXT);",
    "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id, timestamp, data) WITHOUT ROWID;",
    "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id, timestamp, data);"
    "CREATE TABLE log(x); CREATE TRIGGER t AFTER INSERT ON messages BEGIN"
    " INSERT INTO log VALUES (zeroblob(1000)); END;",
};

/// Writes the rows: CustomMsg CDR by the built-in definition (a byte picks text instead).
void insert_rows(sqlite3* db, Choices& c, const char* columns) {
  using namespace uavtrack;
  const std::string type = "livox_ros_driver2/CustomMsg";
  const MsgDefinition def =
      detail::parse_ros2_definition(detail::builtin_ros2_definition(type), type, "fuzz.db3");
  sqlite3_stmt* insert = nullptr;
  const std::string sql = std::string("INSERT INTO messages (id, topic_id, timestamp, ") + columns +
                          ") VALUES (?, ?, ?, ?)";
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &insert, nullptr) != SQLITE_OK) return;
  for (unsigned row = 0, rows = c.below(6); row < rows; ++row) {
    const std::vector<std::uint8_t> cdr = fuzz::MessageWriter(c, def, true).write();
    sqlite3_bind_int(insert, 1, static_cast<int>(row + 1));
    sqlite3_bind_int(insert, 2, static_cast<int>(c.below(3)));
    sqlite3_bind_int64(insert, 3, 1'700'000'000'000'000'000 + c.byte() * 10'000'000LL);
    if (c.below(8) == 0)
      sqlite3_bind_text(insert, 4, "text", -1, SQLITE_STATIC);
    else
      sqlite3_bind_blob(insert, 4, cdr.data(), static_cast<int>(cdr.size()), SQLITE_TRANSIENT);
    sqlite3_step(insert);
    sqlite3_reset(insert);
  }
  sqlite3_finalize(insert);
}

}  // namespace

UAVTRACK_FUZZ_TARGET(sqlite) {
  using namespace uavtrack;
  namespace fs = std::filesystem;
  Choices c(data, size);
  const unsigned topics = c.below(std::size(kTopics)), messages = c.below(std::size(kMessages));
  const fs::path dir = fuzz::scratch_dir() / "sqlite";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "bag_0.db3";
  sqlite3* db = nullptr;
  sqlite3_open(file.c_str(), &db);
  // A statement SQLite refuses (no fts5, say) leaves the schema without it: imported all the same.
  sqlite3_exec(db, kTopics[topics], nullptr, nullptr, nullptr);
  sqlite3_exec(db, kMessages[messages], nullptr, nullptr, nullptr);
  insert_rows(db, c, messages == 2 ? "raw" : "data");
  sqlite3_close(db);
  const int result = fuzz::guarded([&] {
    (void)import_rosbag2(file, fuzz::scratch_dir() / "imported", fuzz::bag_options(size));
  });
  if (std::distance(fs::directory_iterator(dir), {}) != 1) {
    std::fprintf(stderr, "reading the bag wrote beside it\n");
    std::abort();
  }
  return result;
}
