// The batch module's parts: SHA-256 against the FIPS 180-2 test vectors, shard assignment
// (a partition, balanced, independent of the machine), CSV through libcsv, input expansion and
// the worker pool's isolation of crashing tasks and its reuse of workers.
#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "batch/batch_input.hpp"
#include "batch/content_hash.hpp"
#include "batch/shard.hpp"
#include "batch/worker_pool.hpp"
#include "core/errors.hpp"

namespace fs = std::filesystem;
using namespace optiline::batch;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(OPTILINE_TEST_OUT) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void spit(const fs::path& p, const std::string& s) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << s;
}

std::vector<BatchItem> synthetic_items(std::size_t n) {
  std::vector<BatchItem> items(n);
  for (std::size_t i = 0; i < n; ++i) {
    items[i].index = i;
    items[i].file =
        "season/pilot" + std::to_string(i % 37) + "/flight" + std::to_string(i) + ".igc";
  }
  return items;
}

}  // namespace

TEST(ContentHash, Sha256MatchesFips180Vectors) {
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  // The shard hash is the digest's first 8 bytes, so it is the same on every machine.
  EXPECT_EQ(stable_hash64("abc"), 0xba7816bf8f01cfeaULL);
}

TEST(Shard, ParsesIOverNAndRejectsTheRest) {
  const Shard s = parse_shard("3/8", "--shard");
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.count, 8);
  for (const char* bad : {"0/4", "5/4", "1/0", "x/4", "1/", "/4", "2", "1/4/2", "-1/4", "1 /4"}) {
    EXPECT_THROW(parse_shard(bad, "--shard"), optiline::core::InputError) << bad;
  }
}

TEST(Shard, ShardsPartitionTheBatchInBalancedParts) {
  const auto items = synthetic_items(1001);
  for (int n : {1, 2, 3, 7, 64}) {
    std::set<std::size_t> seen;
    std::size_t smallest = items.size(), largest = 0;
    for (int i = 1; i <= n; ++i) {
      const auto part = select_shard(items, {i, n});
      smallest = std::min(smallest, part.size());
      largest = std::max(largest, part.size());
      for (std::size_t k = 0; k < part.size(); ++k) {
        if (k > 0) {
          EXPECT_LT(part[k - 1].index, part[k].index) << "batch order is kept";
        }
        EXPECT_TRUE(seen.insert(part[k].index).second) << "item in two shards, n=" << n;
      }
    }
    EXPECT_EQ(seen.size(), items.size()) << "every item in some shard, n=" << n;
    EXPECT_LE(largest - smallest, 1u) << "n=" << n;
  }
}

TEST(Shard, AssignmentDependsOnTheFilesNotOnTheirOrder) {
  // A machine that lists the folder in another order still takes the same files.
  auto items = synthetic_items(200);
  auto reversed = items;
  std::reverse(reversed.begin(), reversed.end());
  for (std::size_t i = 0; i < reversed.size(); ++i) reversed[i].index = i;
  std::set<std::string> a, b;
  for (const auto& it : select_shard(items, {2, 5})) a.insert(it.file);
  for (const auto& it : select_shard(reversed, {2, 5})) b.insert(it.file);
  EXPECT_EQ(a, b);
  // ... and it is not simply every n-th item of the batch order.
  std::set<std::string> strided;
  for (std::size_t i = 1; i < items.size(); i += 5) strided.insert(items[i].file);
  EXPECT_NE(a, strided);
}

TEST(Csv, QuotedFieldsRoundTripThroughLibcsv) {
  const std::vector<std::string> fields = {"plain", "with,comma", "with \"quotes\"", "two\nlines",
                                           ""};
  const std::string text = csv_record({"a", "b", "c", "d", "e"}) + csv_record(fields);
  EXPECT_EQ(csv_record(fields), "plain,\"with,comma\",\"with \"\"quotes\"\"\",\"two\nlines\",\n");
  const auto rows = parse_csv(text, "t.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1], fields);
  EXPECT_THROW(parse_csv("a,b\n\"open,c\n", "t.csv"), optiline::core::InputError);
}

TEST(ExpandInputs, FoldersRecurseManifestsResolveAndDuplicatesAreRows) {
  const fs::path d = fresh_dir("expand");
  spit(d / "season/b/two.IGC", "x");
  spit(d / "season/a/one.igc", "x");
  spit(d / "season/a/notes.txt", "x");
  spit(d / "season/a/deep/er/three.Igc", "x");
  spit(d / "lists/m.csv",
       "file,pilot,rules,claim\n"
       "../season/a/one.igc,\"Doe, Jane\",ffvl,\n"
       "../season/a/one.igc,,,\n"
       "../season/a/one.igc,,,\n"
       "/abs/x.igc,,,\n"
       ",,,\n"
       "too,many,fields,here,!\n");
  const auto items = expand_inputs({(d / "season").string(), (d / "lists/m.csv").string()}, ".igc");
  ASSERT_EQ(items.size(), 9u);
  EXPECT_EQ(items[0].file, (d / "season/a/deep/er/three.Igc").string());
  EXPECT_EQ(items[1].file, (d / "season/a/one.igc").string());
  EXPECT_EQ(items[2].file, (d / "season/b/two.IGC").string());
  EXPECT_EQ(items[3].file, (d / "lists/../season/a/one.igc").string());
  EXPECT_EQ(items[3].pilot, "Doe, Jane");
  EXPECT_EQ(items[3].rules, "ffvl");
  EXPECT_EQ(items[3].source, (d / "lists/m.csv").string() + ":2");
  EXPECT_TRUE(items[3].error.empty());
  EXPECT_TRUE(items[4].error.empty()) << "other rules: another item";
  EXPECT_NE(items[5].error.find("the same file"), std::string::npos) << items[5].error;
  EXPECT_EQ(items[6].file, "/abs/x.igc");
  EXPECT_NE(items[7].error.find("empty \"file\""), std::string::npos);
  EXPECT_NE(items[8].error.find("5 fields"), std::string::npos);
  std::set<std::string> ids;
  for (std::size_t i = 0; i < items.size(); ++i) {
    EXPECT_EQ(items[i].index, i);
    EXPECT_TRUE(ids.insert(items[i].id).second) << items[i].id;
  }
  EXPECT_THROW(expand_inputs({(d / "missing").string()}, ".igc"), optiline::core::InputError);
  EXPECT_THROW(expand_inputs({(d / "season/a/notes.txt").string()}, ".igc"),
               optiline::core::InputError);
  spit(d / "bad.csv", "path,pilot\nx.igc,a\n");
  EXPECT_THROW(expand_inputs({(d / "bad.csv").string()}, ".igc"), optiline::core::InputError);
}

TEST(WorkerPool, ACrashingTaskFailsAloneAndEveryOtherTaskReturns) {
  std::vector<TaskOutcome> got(6);
  std::vector<int> calls(6, 0);
  run_workers(
      6, 3,
      [](std::size_t i) -> std::string {
        if (i == 1) std::raise(SIGKILL);  // as the OOM killer would (ASan catches SIGSEGV)
        if (i == 2) throw std::runtime_error("boom");
        if (i == 3) std::_Exit(9);
        return std::string(100000 + i, 'a' + static_cast<char>(i));  // more than a pipe buffer
      },
      [&](std::size_t i, const TaskOutcome& o) {
        got[i] = o;
        ++calls[i];
      });
  for (int c : calls) EXPECT_EQ(c, 1);
  for (std::size_t i : {0u, 4u, 5u}) {
    EXPECT_TRUE(got[i].ok);
    EXPECT_EQ(got[i].output, std::string(100000 + i, 'a' + static_cast<char>(i)));
    EXPECT_GT(got[i].max_rss_kib, 0);
  }
  EXPECT_FALSE(got[1].ok);
  EXPECT_NE(got[1].output.find("signal 9"), std::string::npos) << got[1].output;
  EXPECT_FALSE(got[2].ok);
  EXPECT_EQ(got[2].output, "internal error: boom");
  EXPECT_FALSE(got[3].ok);
  EXPECT_NE(got[3].output.find("status 9"), std::string::npos) << got[3].output;
}

// A worker serves tasks in turn (its heap reused, the point of the pool's speed), a task that
// throws leaves it serving, a task that kills it gets the next one a fresh worker, and every
// kTasksPerWorker tasks a fresh one takes over.
TEST(WorkerPool, WorkersServeTasksInTurnAndAreReplacedAfterADeathOrTheirQuota) {
  const auto pid_of = [](std::size_t count, int jobs, const std::function<void(std::size_t)>& f) {
    std::vector<std::string> pids(count);
    run_workers(
        count, jobs,
        [&f](std::size_t i) {
          f(i);
          return std::to_string(::getpid());
        },
        [&](std::size_t i, const TaskOutcome& o) { pids[i] = o.ok ? o.output : "failed"; });
    return pids;
  };
  const std::string parent = std::to_string(::getpid());
  // One worker: a throwing task does not end it.
  std::vector<std::string> one = pid_of(6, 1, [](std::size_t i) {
    if (i == 2) throw std::runtime_error("boom");
  });
  EXPECT_EQ(one[2], "failed");
  for (std::size_t i : {0u, 1u, 3u, 4u, 5u}) {
    EXPECT_EQ(one[i], one[0]) << i;
    EXPECT_NE(one[i], parent);
  }
  // A worker killed in mid-task: that task fails, a new worker (a new pid) takes the rest.
  std::vector<std::string> killed = pid_of(8, 1, [](std::size_t i) {
    if (i == 3) std::raise(SIGKILL);
  });
  EXPECT_EQ(killed[3], "failed");
  for (std::size_t i : {1u, 2u}) EXPECT_EQ(killed[i], killed[0]);
  for (std::size_t i : {5u, 6u, 7u}) EXPECT_EQ(killed[i], killed[4]);
  EXPECT_NE(killed[4], killed[0]);
  // Two workers over more than two quotas: each pid serves at most kTasksPerWorker tasks and
  // there are just enough of them.
  const std::size_t n = 2 * kTasksPerWorker + 10;
  std::map<std::string, std::size_t> served;
  for (const std::string& p : pid_of(n, 2, [](std::size_t) {})) ++served[p];
  EXPECT_EQ(served.count("failed"), 0u);
  EXPECT_GE(served.size(), 3u);
  EXPECT_LE(served.size(), 4u);
  for (const auto& [p, k] : served) EXPECT_LE(k, kTasksPerWorker) << p;
}
