// ROS 2 bags as rosbag2's sqlite3 storage keeps them: a table topics(id, name, type,
// serialization_format, ...) and a table messages(id, topic_id, timestamp, data), timestamp
// the record time in ns and data the CDR bytes. Every rosbag2 schema version has these
// columns (later ones add qos, type hashes, message definitions and a metadata table, none of
// which a radar sequence needs), so neither the schema version nor metadata.yaml is read.
// The writer creates the two tables as schema version 2 (no schema table; topics with an
// empty offered_qos_profiles), which rosbag2 still reads, and writes CDR little endian.
#include <sqlite3.h>

#include <filesystem>
#include <map>
#include <mutex>

#include "cfear/error.h"
#include "datasets/bag_io.h"
#include "datasets/cdr.h"

namespace cfear::detail {

namespace {

// A statement that is finalised however the caller leaves.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const std::string& where) : db_(db) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK)
      throw Error(where, failure());
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  sqlite3_stmt* get() const { return stmt_; }
  // SQLITE_ROW or SQLITE_DONE; anything else (a corrupt page, a short read) throws.
  int step(const std::string& where) {
    const int rc = sqlite3_step(stmt_);
    if (rc != SQLITE_ROW && rc != SQLITE_DONE) throw Error(where, failure());
    return rc;
  }
  std::string text(int column) const {
    const unsigned char* t = sqlite3_column_text(stmt_, column);
    return t ? std::string(reinterpret_cast<const char*>(t)) : std::string();
  }

 private:
  std::string failure() const {
    return std::string("not a readable ROS 2 bag (SQLite: ") + sqlite3_errmsg(db_) + ")";
  }
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

struct Database {
  sqlite3* db = nullptr;
  ~Database() { sqlite3_close(db); }
  void exec(const std::string& sql, const std::string& where) {
    char* message = nullptr;
    if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
      const std::string text = message ? message : sqlite3_errmsg(db);
      sqlite3_free(message);
      throw Error(where, "SQLite: " + text);
    }
  }
};

std::int64_t pragmaValue(sqlite3* db, const char* pragma, const std::string& where) {
  Statement s(db, std::string("PRAGMA ") + pragma, where);
  return s.step(where) == SQLITE_ROW ? sqlite3_column_int64(s.get(), 0) : 0;
}

class Ros2Messages : public BagMessages {
 public:
  explicit Ros2Messages(const std::string& path) : path_(path) {
    if (sqlite3_open_v2(path.c_str(), &db_.db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK)
      throw Error(path, std::string("cannot open (") +
                            (db_.db ? sqlite3_errmsg(db_.db) : "out of memory") + ")");
    // A file cut short still opens and answers queries from the pages it has; the database
    // header says how long the file was written.
    const std::int64_t pages = pragmaValue(db_.db, "page_count", path);
    const std::int64_t page_size = pragmaValue(db_.db, "page_size", path);
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec && static_cast<std::uintmax_t>(pages * page_size) > size)
      throw Error(path, "truncated: the database has " + std::to_string(pages * page_size) +
                            " bytes but the file " + std::to_string(size));
    Statement s(db_.db, "SELECT name, type, serialization_format FROM topics ORDER BY id", path);
    while (s.step(path) == SQLITE_ROW) topics_.push_back({s.text(0), s.text(1), s.text(2)});
  }

  std::vector<BagTopic> topics() const override {
    std::vector<BagTopic> out;
    for (const Topic& t : topics_) out.push_back({t.name, t.type});
    return out;
  }

  std::size_t select(const std::string& topic, RosType type) override {
    for (const Topic& t : topics_) {
      if (t.name != topic) continue;
      if (t.type != ros2TypeName(type))
        throw Error(path_, "topic " + topic + " holds " + t.type + ", not " + ros2TypeName(type));
      if (t.format != "cdr")
        throw Error(path_,
                    "topic " + topic + " is serialized as '" + t.format + "'; only cdr is read");
    }
    std::vector<std::int64_t>& ids = selected_[topic];
    ids.clear();
    Statement s(db_.db,
                "SELECT messages.id FROM messages JOIN topics ON messages.topic_id = topics.id "
                "WHERE topics.name = ?1 ORDER BY messages.timestamp, messages.id",
                path_);
    sqlite3_bind_text(s.get(), 1, topic.c_str(), -1, SQLITE_TRANSIENT);
    while (s.step(path_) == SQLITE_ROW) ids.push_back(sqlite3_column_int64(s.get(), 0));
    return ids.size();
  }

  ImageMessage image(const std::string& topic, std::size_t i,
                     const std::string& where) const override {
    ImageMessage m;
    withData(topic, i, where, [&](const std::uint8_t* data, std::size_t size) {
      m = decodeImage(data, size, Wire::kCdr, where);
    });
    return m;
  }

  OdometryMessage odometry(const std::string& topic, std::size_t i,
                           const std::string& where) const override {
    OdometryMessage m;
    withData(topic, i, where, [&](const std::uint8_t* data, std::size_t size) {
      m = decodeOdometry(data, size, Wire::kCdr, where);
    });
    return m;
  }

 private:
  struct Topic {
    std::string name, type, format;
  };

  // Hands the message's bytes to `use` while the connection is held (the blob lives until
  // the statement moves on).
  template <typename Use>
  void withData(const std::string& topic, std::size_t i, const std::string& where,
                const Use& use) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    const std::int64_t id = selected_.at(topic).at(i);
    Statement s(db_.db, "SELECT data FROM messages WHERE id = ?1", where);
    sqlite3_bind_int64(s.get(), 1, id);
    if (s.step(where) != SQLITE_ROW) throw Error(where, "the message row is gone");
    const int size = sqlite3_column_bytes(s.get(), 0);
    const auto* data = static_cast<const std::uint8_t*>(sqlite3_column_blob(s.get(), 0));
    use(data ? data : reinterpret_cast<const std::uint8_t*>(""), static_cast<std::size_t>(size));
  }

  std::string path_;
  Database db_;
  std::vector<Topic> topics_;
  std::map<std::string, std::vector<std::int64_t>> selected_;
  mutable std::mutex mutex_;
};

class Ros2Sink : public BagSink {
 public:
  Ros2Sink(const std::string& file, const std::string& where) : where_(where) {
    if (sqlite3_open_v2(file.c_str(), &db_.db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE,
                        nullptr) != SQLITE_OK)
      throw Error(where, std::string("cannot create (") +
                             (db_.db ? sqlite3_errmsg(db_.db) : "out of memory") + ")");
    // One transaction and no journal: the file is a temporary one, renamed into place only
    // once it is complete, so there is nothing for a journal to protect.
    db_.exec("PRAGMA journal_mode = OFF; PRAGMA synchronous = OFF;", where_);
    db_.exec(
        "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, "
        "serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL);"
        "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, "
        "timestamp INTEGER NOT NULL, data BLOB NOT NULL);"
        "CREATE INDEX timestamp_idx ON messages (timestamp ASC);"
        "BEGIN TRANSACTION;",
        where_);
  }

  void image(const std::string& topic, std::int64_t time_ns, const ImageMessage& m) override {
    insert(topic, RosType::kImage, time_ns, encodeImage(m, Wire::kCdr, where_));
  }
  void odometry(const std::string& topic, std::int64_t time_ns, const OdometryMessage& m) override {
    insert(topic, RosType::kOdometry, time_ns, encodeOdometry(m, Wire::kCdr, where_));
  }
  void transform(const std::string& topic, std::int64_t time_ns,
                 const OdometryMessage& m) override {
    insert(topic, RosType::kTransforms, time_ns, encodeTransform(m, Wire::kCdr, where_));
  }
  void close() override {
    insert_.reset();  // a statement left open would keep the database from closing
    db_.exec("COMMIT;", where_);
    if (sqlite3_close(db_.db) != SQLITE_OK)
      throw Error(where_, std::string("cannot finish (") + sqlite3_errmsg(db_.db) + ")");
    db_.db = nullptr;
  }

 private:
  void insert(const std::string& topic, RosType type, std::int64_t time_ns,
              const std::vector<std::uint8_t>& data) {
    auto it = topic_ids_.find(topic);
    if (it == topic_ids_.end()) {
      Statement s(db_.db,
                  "INSERT INTO topics (name, type, serialization_format, offered_qos_profiles) "
                  "VALUES (?1, ?2, 'cdr', '')",
                  where_);
      sqlite3_bind_text(s.get(), 1, topic.c_str(), -1, SQLITE_TRANSIENT);
      sqlite3_bind_text(s.get(), 2, ros2TypeName(type).c_str(), -1, SQLITE_TRANSIENT);
      s.step(where_);
      it = topic_ids_.emplace(topic, std::make_pair(sqlite3_last_insert_rowid(db_.db), type)).first;
    }
    if (it->second.second != type)
      throw Error(where_, "topic " + topic + " already holds " + ros2TypeName(it->second.second) +
                              ", not " + ros2TypeName(type));
    if (!insert_)
      insert_ = std::make_unique<Statement>(
          db_.db, "INSERT INTO messages (topic_id, timestamp, data) VALUES (?1, ?2, ?3)", where_);
    sqlite3_stmt* s = insert_->get();
    sqlite3_reset(s);
    sqlite3_bind_int64(s, 1, it->second.first);
    sqlite3_bind_int64(s, 2, time_ns);
    sqlite3_bind_blob64(s, 3, data.data(), data.size(), SQLITE_STATIC);
    insert_->step(where_);
  }

  std::string where_;
  Database db_;
  std::map<std::string, std::pair<std::int64_t, RosType>> topic_ids_;
  std::unique_ptr<Statement> insert_;
};

}  // namespace

std::string ros2TypeName(RosType type) {
  switch (type) {
    case RosType::kImage:
      return "sensor_msgs/msg/Image";
    case RosType::kOdometry:
      return "nav_msgs/msg/Odometry";
    case RosType::kTransforms:
      return "tf2_msgs/msg/TFMessage";
  }
  return "";
}

std::unique_ptr<BagMessages> openRos2Messages(const std::string& db3_path) {
  return std::make_unique<Ros2Messages>(db3_path);
}

std::unique_ptr<BagSink> createRos2Sink(const std::string& file, const std::string& where) {
  return std::make_unique<Ros2Sink>(file, where);
}

}  // namespace cfear::detail
