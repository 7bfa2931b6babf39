// The result store's entries (store.h): written atomically, read back whole and checked, a
// folder of the user's never taken, pruned by age and size without touching what is not its own.
#include "pipeline/store/store.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "pipeline/common/content_digest.h"
#include "pipeline/store/code_identity.h"
#include "tests/support/scratch_dir.h"

namespace smc::store {
namespace {
namespace fs = std::filesystem;

fs::path Scratch(const std::string& name) {
  const fs::path d = test_support::TempPath("store_" + name);
  fs::remove_all(d);
  return d;
}

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

const std::string kKey = Sha256Hex("a key");
const std::string kOtherKey = Sha256Hex("another key");

fs::path EntryFile(const Store& st, const std::string& key) {
  return fs::path(st.dir()) / "entries" / key.substr(0, 2) / key;
}

TEST(Store, PutThenGetGivesTheBytesBack) {
  const Store st = Store::Open(Scratch("roundtrip").string());
  std::string problem = "unset";
  EXPECT_FALSE(st.Get(kKey, &problem).has_value());
  EXPECT_EQ(problem, "");
  const std::string payload("binary\0bytes\n\xff", 14);
  EXPECT_EQ(st.Put(kKey, payload), "");
  EXPECT_EQ(st.Get(kKey, &problem).value(), payload);
  EXPECT_EQ(problem, "");
  EXPECT_TRUE(fs::is_empty(fs::path(st.dir()) / "tmp"));
  EXPECT_EQ(st.Put(kKey, "second"), "");  // replaced atomically
  EXPECT_EQ(st.Get(kKey, &problem).value(), "second");
  EXPECT_NE(st.Put("not-a-key", "x"), "");
}

TEST(Store, ATornOrAlteredOrMisplacedEntryIsAProblemNotAResult) {
  const Store st = Store::Open(Scratch("damaged").string());
  ASSERT_EQ(st.Put(kKey, std::string(1000, 'x')), "");
  const fs::path file = EntryFile(st, kKey);
  const std::string whole = Read(file);
  std::string problem;
  std::ofstream(file, std::ios::binary | std::ios::trunc) << whole.substr(0, whole.size() - 7);
  EXPECT_FALSE(st.Get(kKey, &problem).has_value());
  EXPECT_NE(problem.find("a torn write"), std::string::npos) << problem;
  std::string flipped = whole;
  flipped.back() = 'y';
  std::ofstream(file, std::ios::binary | std::ios::trunc) << flipped;
  EXPECT_FALSE(st.Get(kKey, &problem).has_value());
  EXPECT_NE(problem.find("does not match its digest"), std::string::npos) << problem;
  std::ofstream(file, std::ios::binary | std::ios::trunc) << "";
  EXPECT_FALSE(st.Get(kKey, &problem).has_value());
  EXPECT_NE(problem.find("entry heading"), std::string::npos) << problem;
  // Another key's entry copied under this key.
  ASSERT_EQ(st.Put(kOtherKey, "other"), "");
  fs::copy_file(EntryFile(st, kOtherKey), file, fs::copy_options::overwrite_existing);
  EXPECT_FALSE(st.Get(kKey, &problem).has_value());
  EXPECT_NE(problem.find("another key"), std::string::npos) << problem;
  EXPECT_EQ(st.Put(kKey, "mended"), "");
  EXPECT_EQ(st.Get(kKey, &problem).value(), "mended");
}

TEST(Store, OpensOnlyWhatItMadeOrAnEmptyFolder) {
  const fs::path user = Scratch("user");
  fs::create_directories(user);
  std::ofstream(user / "thesis.tex") << "mine\n";
  EXPECT_THROW(Store::Open(user.string()), StoreRefused);
  EXPECT_EQ(Read(user / "thesis.tex"), "mine\n");
  EXPECT_FALSE(fs::exists(user / ".smc-store"));
  const fs::path file = Scratch("file");
  std::ofstream(file) << "a file\n";
  EXPECT_THROW(Store::Open(file.string()), StoreRefused);
  const fs::path fake = Scratch("fake_marker");
  fs::create_directories(fake);
  std::ofstream(fake / ".smc-store") << "something else\n";
  EXPECT_THROW(Store::Open(fake.string()), StoreRefused);
  const fs::path empty = Scratch("empty");
  fs::create_directories(empty);
  const Store st = Store::Open(empty.string());
  EXPECT_NE(Read(empty / ".smc-store").find("token "), std::string::npos);
  EXPECT_NO_THROW(Store::Open(empty.string()));  // its own, again
}

TEST(Store, PruneRemovesOldThenLeastRecentlyUsedEntriesAndOnlyThose) {
  const Store st = Store::Open(Scratch("prune").string());
  const std::string k1 = Sha256Hex("1"), k2 = Sha256Hex("2"), k3 = Sha256Hex("3");
  for (const auto& k : {k1, k2, k3}) ASSERT_EQ(st.Put(k, std::string(4000, 'p')), "");
  const auto now = fs::file_time_type::clock::now();
  fs::last_write_time(EntryFile(st, k1), now - std::chrono::hours(24 * 10));
  fs::last_write_time(EntryFile(st, k2), now - std::chrono::hours(24 * 2));
  std::ofstream(fs::path(st.dir()) / "entries" / "readme.txt") << "not an entry\n";
  std::ofstream(fs::path(st.dir()) / "tmp" / (k1 + ".1.abc")) << "smc-store-entry 1\nkey";  // pid 1 runs
  std::ofstream(fs::path(st.dir()) / "tmp" / (k2 + ".999999999.abc")) << "smc-store-entry 1\n";
  std::ofstream(fs::path(st.dir()) / "tmp" / "mine.txt") << "hands off\n";
  PruneResult r = st.Prune({5.0, 0});
  EXPECT_EQ(r.entries_removed, 1u);
  EXPECT_EQ(r.entries_kept, 2u);
  EXPECT_EQ(r.temporaries_removed, 1u);  // the dead process's, not pid 1's
  EXPECT_EQ(r.foreign_left, 2u);
  EXPECT_FALSE(fs::exists(EntryFile(st, k1)));
  EXPECT_TRUE(fs::exists(fs::path(st.dir()) / "tmp" / (k1 + ".1.abc")));
  std::string problem;
  ASSERT_TRUE(st.Get(k2, &problem).has_value());  // used: now the most recent
  r = st.Prune({-1.0, 5000});
  EXPECT_EQ(r.entries_kept, 1u);
  EXPECT_TRUE(fs::exists(EntryFile(st, k2)));
  EXPECT_FALSE(fs::exists(EntryFile(st, k3)));
  EXPECT_EQ(Read(fs::path(st.dir()) / "entries" / "readme.txt"), "not an entry\n");
  EXPECT_EQ(Read(fs::path(st.dir()) / "tmp" / "mine.txt"), "hands off\n");
}

TEST(CodeIdentity, IsTheBinarysBuildId) {
  const std::string& id = CodeIdentity();
  ASSERT_EQ(id.rfind("build-id:", 0), 0u) << id;
  EXPECT_GE(id.size(), std::string("build-id:").size() + 32);
  EXPECT_EQ(&id, &CodeIdentity());
}

}  // namespace
}  // namespace smc::store
