// The store engines' shard protocol, called directly (server/store.hpp), on SQLite and on
// a real PostgreSQL: a result is written once, only by the current lease holder, so a
// holder whose lease was taken over cannot overwrite the new holder's result.
#include "server/store.hpp"

#include <thread>

#include <sqlite3.h>

#include "tests/server/postgres_process.hpp"

namespace rollres::testing {
namespace {

using server::JobRecord;
using server::Store;
using server::StoreTuning;

enum class Engine { sqlite, postgresql };

std::string engine_name(const ::testing::TestParamInfo<Engine>& info) {
  return info.param == Engine::sqlite ? "sqlite" : "postgresql";
}

class StoreProtocol : public ::testing::TestWithParam<Engine> {
 protected:
  void SetUp() override {
    server::StoreOptions o;
    o.data_dir = dir_.path();
    if (GetParam() == Engine::postgresql) o.spec = shared_postgres().fresh_database();
    store_ = server::open_store(o);
    store_->attach("a/1");  // this test process is replica a; b is another
    tuning_.lease_s = 1;
    uri_ = o.spec;
  }
  // Runs `sql` on the store's database behind the store's back (a damaged or edited row).
  void tamper(const std::string& sql) {
    if (GetParam() == Engine::postgresql) {
      shared_postgres().sql(PostgresProcess::database_of(uri_), sql);
      return;
    }
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open((dir_ / "rollres.db").c_str(), &db), SQLITE_OK);
    char* msg = nullptr;
    const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &msg);
    const std::string why = msg ? msg : "";
    sqlite3_free(msg);
    sqlite3_close(db);
    ASSERT_EQ(rc, SQLITE_OK) << why;
  }
  // A selftest job of `shards` shards, not yet inserted.
  JobRecord job_record(std::size_t shards) {
    JobRecord j;
    j.id = "job" + std::to_string(++jobs_);
    j.analysis = "selftest";
    j.request = "{}";
    j.request_sha256 = std::string(64, '0');
    j.shards = shards;
    j.created_at = server::utc_now();
    return j;
  }
  JobRecord new_job(std::size_t shards) { return store_->insert_job(job_record(shards)).first; }
  // Makes a's lease stale: on PostgreSQL by letting it expire; on SQLite, whose leases are
  // the one live process's, any other owner already sees it as a dead holder's.
  void let_lease_expire() {
    if (GetParam() == Engine::postgresql) std::this_thread::sleep_for(std::chrono::milliseconds(1300));
  }
  TempDir dir_;
  std::unique_ptr<Store> store_;
  StoreTuning tuning_;
  std::string uri_;
  int jobs_ = 0;
};

TEST_P(StoreProtocol, AStaleLeaseHolderCannotOverwriteTheResultOfTheOneThatTookItOver) {
  const JobRecord job = new_job(1);
  const auto a = store_->claim_shard("a/1", tuning_);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->lease.job_id, job.id);
  EXPECT_FALSE(a->reclaimed);
  EXPECT_FALSE(store_->claim_shard("a/1", tuning_)) << "one shard, already leased";
  let_lease_expire();
  const auto b = store_->claim_shard("b/1", tuning_);
  ASSERT_TRUE(b) << "the expired lease is reclaimed";
  EXPECT_TRUE(b->reclaimed);
  EXPECT_EQ(b->lease.index, a->lease.index);
  EXPECT_GT(b->lease.token, a->lease.token);
  EXPECT_EQ(b->job.interruptions, 1);

  EXPECT_FALSE(store_->renew("a/1", {a->lease}, tuning_).at(0).held);
  const auto put_b = store_->put_shard("b/1", b->lease, R"({"by":"b"})", 0);
  EXPECT_TRUE(put_b.written);
  EXPECT_TRUE(put_b.complete);
  const auto put_a = store_->put_shard("a/1", a->lease, R"({"by":"a"})", 0);
  EXPECT_FALSE(put_a.written);
  // And b cannot write twice either.
  EXPECT_FALSE(store_->put_shard("b/1", b->lease, R"({"by":"b again"})", 0).written);
  const auto shards = store_->shards(job.id);
  ASSERT_EQ(shards.size(), 1u);
  EXPECT_EQ(shards[0].second, R"({"by":"b"})");
  EXPECT_EQ(store_->job(job.id)->done, 1u);
}

TEST_P(StoreProtocol, AShardWhoseRunsKeepDyingFailsItsJobInsteadOfBeingClaimedAgain) {
  tuning_.max_interruptions = 2;
  const JobRecord job = new_job(2);
  const auto a = store_->claim_shard("a/1", tuning_);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->lease.index, 0u);
  let_lease_expire();
  const auto b = store_->claim_shard("b/1", tuning_);  // a died running shard 0
  ASSERT_TRUE(b);
  EXPECT_EQ(b->lease.index, 0u);
  EXPECT_TRUE(b->reclaimed);
  EXPECT_EQ(b->job.interruptions, 1);
  let_lease_expire();
  // b died running it too: the second lost run of shard 0 reaches the limit. Its job is
  // stopped as interrupted, and shard 1, still open, is not handed out.
  EXPECT_FALSE(store_->claim_shard("a/1", tuning_));
  const auto after = store_->job(job.id);
  ASSERT_TRUE(after);
  EXPECT_EQ(after->stop, "interrupted");
  EXPECT_EQ(after->interruptions, 2);
  EXPECT_NE(after->error.find("shard 0"), std::string::npos) << after->error;
  EXPECT_FALSE(store_->put_shard("b/1", b->lease, "{}", 0).written);
}

TEST_P(StoreProtocol, AReleasedLeaseIsClaimedAgainWithoutAnInterruptionAndItsHolderCannotWrite) {
  const JobRecord job = new_job(2);
  const auto a = store_->claim_shard("a/1", tuning_);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->lease.index, 0u);
  store_->release("a/1", a->lease);  // a drain's checkpoint
  const auto b = store_->claim_shard("b/1", tuning_);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->lease.index, 0u);
  EXPECT_FALSE(b->reclaimed);
  EXPECT_EQ(b->job.interruptions, 0);
  EXPECT_FALSE(store_->put_shard("a/1", a->lease, "{}", 0).written);
  EXPECT_TRUE(store_->put_shard("b/1", b->lease, "{}", 0).written);
}

TEST_P(StoreProtocol, AStopReachesTheHolderThroughTheRenewalAndSettlesOnceReleased) {
  const JobRecord job = new_job(3);
  const auto a = store_->claim_shard("a/1", tuning_);
  ASSERT_TRUE(a);
  EXPECT_TRUE(store_->settle_candidates(job.id).empty());
  EXPECT_TRUE(store_->request_stop(job.id, "cancelled", ""));
  EXPECT_FALSE(store_->request_stop(job.id, "failed", "{}")) << "the first stop stands";
  const auto st = store_->renew("a/1", {a->lease}, tuning_);
  ASSERT_EQ(st.size(), 1u);
  EXPECT_TRUE(st[0].held);
  EXPECT_EQ(st[0].stop, "cancelled");
  EXPECT_FALSE(store_->claim_shard("b/1", tuning_)) << "a stopped job's shards are not claimed";
  EXPECT_TRUE(store_->settle_candidates(job.id).empty()) << "a live lease: not yet";
  store_->release("a/1", a->lease);
  const auto ready = store_->settle_candidates(job.id);
  ASSERT_EQ(ready.size(), 1u);
  EXPECT_EQ(ready[0].stop, "cancelled");
  EXPECT_TRUE(store_->finish(job.id, "cancelled", "{}", "", true));
  EXPECT_FALSE(store_->finish(job.id, "failed", "", "{}", false)) << "finished once";
  EXPECT_EQ(store_->job(job.id)->state, "cancelled");
}

// A finished job drops its shard rows, unless it keeps them (an analysis whose CSV is made
// from them, the Monte Carlo's samples); kept ones go with the job when it is purged.
TEST_P(StoreProtocol, AFinishedJobKeepsItsShardsOnlyWhenAsked) {
  const JobRecord dropped = new_job(1), kept = new_job(2);
  for (int n = 0; n < 3; ++n) {
    const auto c = store_->claim_shard("a/1", tuning_);
    ASSERT_TRUE(c);
    ASSERT_TRUE(store_->put_shard("a/1", c->lease, "{\"n\":" + std::to_string(n) + "}", 0).written);
  }
  ASSERT_TRUE(store_->finish(dropped.id, "succeeded", "{}", "", false));
  ASSERT_TRUE(store_->finish(kept.id, "succeeded", "{}", "", false, true));
  EXPECT_TRUE(store_->shards(dropped.id).empty());
  const auto shards = store_->shards(kept.id);
  ASSERT_EQ(shards.size(), 2u);
  EXPECT_EQ(shards[0].first, 0u);
  EXPECT_EQ(shards[1].first, 1u);
  EXPECT_FALSE(store_->claim_shard("a/1", tuning_)) << "a finished job's shards are not claimed";
  EXPECT_EQ(store_->purge_finished_before("9999-12-31T23:59:59Z"), 2u);
  EXPECT_TRUE(store_->shards(kept.id).empty());
}

// Kept shards read a page at a time (a job's CSV download): the pages are in index order,
// start at `first` (which need not be a shard's index), hold at most `count`, and together are
// the whole read.
TEST_P(StoreProtocol, KeptShardsAreReadInPagesInIndexOrder) {
  const JobRecord job = new_job(5);
  for (int n = 0; n < 5; ++n) {
    const auto c = store_->claim_shard("a/1", tuning_);
    ASSERT_TRUE(c);
    ASSERT_TRUE(store_->put_shard("a/1", c->lease, "{\"n\":" + std::to_string(c->lease.index) + "}", 0).written);
  }
  ASSERT_TRUE(store_->finish(job.id, "succeeded", "{}", "", false, true));
  const auto all = store_->shards(job.id);
  ASSERT_EQ(all.size(), 5u);
  std::vector<std::pair<std::size_t, std::string>> paged;
  for (std::size_t next = 0;;) {
    const auto page = store_->shards(job.id, next, 2);
    if (page.empty()) break;
    EXPECT_LE(page.size(), 2u);
    paged.insert(paged.end(), page.begin(), page.end());
    next = page.back().first + 1;
  }
  EXPECT_EQ(paged, all);
  for (std::size_t i = 0; i < all.size(); ++i) EXPECT_EQ(all[i].second, "{\"n\":" + std::to_string(i) + "}");
  const auto tail = store_->shards(job.id, 3, 10);
  ASSERT_EQ(tail.size(), 2u);
  EXPECT_EQ(tail[0].first, 3u);
  EXPECT_TRUE(store_->shards(job.id, 5, 10).empty());
  EXPECT_TRUE(store_->shards(job.id, 0, 0).empty());
}

TEST_P(StoreProtocol, TheIdempotencyKeyNamesOneJob) {
  JobRecord j;
  j.id = "first";
  j.analysis = "selftest";
  j.request = "{}";
  j.request_sha256 = std::string(64, '1');
  j.created_at = server::utc_now();
  j.idempotency_key = "k";
  EXPECT_FALSE(store_->insert_job(j).second);
  j.id = "second";
  const auto again = store_->insert_job(j);
  EXPECT_TRUE(again.second);
  EXPECT_EQ(again.first.id, "first");
  EXPECT_FALSE(store_->job("second"));
}

// The listing (Store::list_jobs): newest first, `before` a cursor on seq, and no request
// in the records (a request is up to --max-body-bytes; the listing shows none).
TEST_P(StoreProtocol, TheListingIsNewestFirstPagesBySeqAndCarriesNoRequest) {
  std::vector<std::string> ids;
  for (int i = 0; i < 5; ++i) ids.push_back(new_job(1).id);
  const std::vector<JobRecord> first = store_->list_jobs(3, 0);
  ASSERT_EQ(first.size(), 3u);
  EXPECT_EQ(first[0].id, ids[4]);
  EXPECT_EQ(first[2].id, ids[2]);
  EXPECT_GT(first[0].seq, first[1].seq);
  const std::vector<JobRecord> rest = store_->list_jobs(3, first.back().seq);
  ASSERT_EQ(rest.size(), 2u);
  EXPECT_EQ(rest[0].id, ids[1]);
  EXPECT_EQ(rest[1].id, ids[0]);
  for (const auto* page : {&first, &rest})
    for (const JobRecord& j : *page) {
      EXPECT_TRUE(j.request.empty()) << j.id;
      EXPECT_EQ(j.request_sha256, std::string(64, '0')) << j.id;
      EXPECT_EQ(j.analysis, "selftest");
    }
  EXPECT_EQ(store_->job(ids[0])->request, "{}");  // one job, read by id, keeps its request
}

// Stored results are checked on read against the SHA-256 written with them, by one check
// for both engines (Store::verified_shard, Store::verified_result): a damaged shard result is
// left out and its shard opened again; a damaged job result is refused as store_damaged.
TEST_P(StoreProtocol, StoredResultsAreCheckedOnReadOnEveryEngine) {
  const JobRecord job = new_job(2);
  for (int i = 0; i < 2; ++i) {
    const auto c = store_->claim_shard("a/1", tuning_);
    ASSERT_TRUE(c);
    ASSERT_TRUE(store_->put_shard("a/1", c->lease, "{\"i\":" + std::to_string(c->lease.index) + "}", 0).written);
  }
  ASSERT_EQ(store_->shards(job.id).size(), 2u);
  tamper("UPDATE shards SET result = '{\"i\":9}' WHERE job_id = '" + job.id + "' AND idx = 1");
  const auto kept = store_->shards(job.id);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].first, 0u);
  EXPECT_EQ(kept[0].second, R"({"i":0})");
  EXPECT_EQ(store_->job(job.id)->done, 1u);
  const auto again = store_->claim_shard("a/1", tuning_);
  ASSERT_TRUE(again) << "the damaged shard is open again";
  EXPECT_EQ(again->lease.index, 1u);
  ASSERT_TRUE(store_->put_shard("a/1", again->lease, R"({"i":1})", 0).written);
  EXPECT_EQ(store_->shards(job.id).size(), 2u);

  ASSERT_TRUE(store_->finish(job.id, "succeeded", R"({"values":[0,1]})", "", false));
  EXPECT_EQ(store_->result(job.id).value_or(""), R"({"values":[0,1]})");
  tamper("UPDATE jobs SET result = '{\"values\":[0,2]}' WHERE id = '" + job.id + "'");
  try {
    store_->result(job.id);
    ADD_FAILURE() << "a damaged result was served";
  } catch (const api::ApiError& e) {
    EXPECT_EQ(e.code(), api::ErrorCode::store_damaged);
    EXPECT_NE(std::string(e.what()).find(job.id), std::string::npos) << e.what();
  }
}

// Work progress (docs/service.md, Jobs): a job's work_done is the sum of its written shards'
// work; a writer whose lease was taken over adds nothing, and a damaged shard opened again
// takes its work back off until it is written again. The unit and total are kept as given.
TEST_P(StoreProtocol, AJobsWorkIsTheSumOverItsWrittenShards) {
  JobRecord j = job_record(3);
  j.work_unit = "samples";
  j.work_total = 600;
  const JobRecord job = store_->insert_job(j).first;
  const JobRecord plain = new_job(1);
  EXPECT_EQ(store_->job(plain.id)->work_unit, "");
  EXPECT_FALSE(store_->job(plain.id)->work_total.has_value());

  const std::int64_t work[3] = {250, 250, 100};
  auto a0 = store_->claim_shard("a/1", tuning_);
  ASSERT_TRUE(a0);
  ASSERT_EQ(a0->job.id, job.id);
  let_lease_expire();
  const auto b0 = store_->claim_shard("b/1", tuning_);  // takes shard 0 over
  ASSERT_TRUE(b0);
  ASSERT_EQ(b0->lease.index, 0u);
  EXPECT_FALSE(store_->put_shard("a/1", a0->lease, "{}", work[0]).written);
  EXPECT_EQ(store_->job(job.id)->work_done, 0);
  ASSERT_TRUE(store_->put_shard("b/1", b0->lease, R"({"i":0})", work[0]).written);
  for (std::size_t i = 1; i < 3; ++i) {
    const auto c = store_->claim_shard("a/1", tuning_);
    ASSERT_TRUE(c);
    ASSERT_EQ(c->lease.index, i);
    ASSERT_TRUE(store_->put_shard("a/1", c->lease, "{\"i\":" + std::to_string(i) + "}", work[i]).written);
  }
  JobRecord now = *store_->job(job.id);
  EXPECT_EQ(now.work_unit, "samples");
  ASSERT_TRUE(now.work_total.has_value());
  EXPECT_EQ(*now.work_total, 600);
  EXPECT_EQ(now.work_done, 600);

  tamper("UPDATE shards SET result = '{\"i\":9}' WHERE job_id = '" + job.id + "' AND idx = 1");
  ASSERT_EQ(store_->shards(job.id).size(), 2u);
  EXPECT_EQ(store_->job(job.id)->work_done, 350) << "the damaged shard's 250 are taken back";
  const auto again = store_->claim_shard("a/1", tuning_);
  ASSERT_TRUE(again);
  ASSERT_EQ(again->lease.index, 1u);
  ASSERT_TRUE(store_->put_shard("a/1", again->lease, R"({"i":1})", work[1]).written);
  EXPECT_EQ(store_->job(job.id)->work_done, 600);
}

INSTANTIATE_TEST_SUITE_P(Engines, StoreProtocol, ::testing::Values(Engine::sqlite, Engine::postgresql), engine_name);

}  // namespace
}  // namespace rollres::testing
