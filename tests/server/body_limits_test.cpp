// Issue 14: --max-body-bytes bounds the decoded body, counted while it is read. A gzip
// bomb (a small body that inflates to gigabytes) and an endless chunked body are cut at
// the limit with a 413; the server's peak resident memory (VmHWM) stays under 100 MB.
#include <zlib.h>

#include "tests/server/raw_http.hpp"
#include "tests/server/server_process.hpp"
#include "tests/server/wire_case.hpp"

namespace rollres::testing {
namespace {

constexpr long kRssBound = 100L << 20;

// A gzip stream that inflates to `mib` MiB of zeros, about 1000 times smaller. Each MiB is
// compressed after a full flush, which resets the compressor, so every MiB after the first
// compresses to the same bytes and the stream is built by repetition. It has no trailer:
// the server must stop long before the end.
std::string gzip_bomb(std::size_t mib) {
  z_stream z{};
  EXPECT_EQ(deflateInit2(&z, 9, Z_DEFLATED, 15 + 16, 9, Z_DEFAULT_STRATEGY), Z_OK);
  const std::string block(1u << 20, '\0');
  auto compress = [&] {
    std::string out;
    char buf[1 << 16];
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(block.data()));
    z.avail_in = static_cast<uInt>(block.size());
    do {
      z.next_out = reinterpret_cast<Bytef*>(buf);
      z.avail_out = sizeof buf;
      deflate(&z, Z_FULL_FLUSH);
      out.append(buf, sizeof buf - z.avail_out);
    } while (z.avail_out == 0);
    return out;
  };
  std::string out = compress();
  const std::string repeated = compress();
  EXPECT_EQ(compress(), repeated);  // the premise of the repetition
  deflateEnd(&z);
  for (std::size_t i = 1; i < mib; ++i) out += repeated;
  return out;
}

class BodyLimits : public ::testing::Test {
 protected:
  void SetUp() override { server_.start(); }
  TempDir dir_;
  ServerProcess server_{dir_.path(), {"--workers", "1"}};  // the default limit, 8 MiB
};

TEST_F(BodyLimits, AGzipBombIsCutAtTheLimitWith413AndNeverBuffered) {
  const std::string bomb = gzip_bomb(2048);  // 2 GiB inflated, as in the issue
  ASSERT_LT(bomb.size(), 4u << 20);
  RawConnection c(server_.port());
  ASSERT_TRUE(c.connected());
  c.send("POST /v1/motion HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Encoding: gzip\r\n"
         "Content-Length: " + std::to_string(bomb.size()) + "\r\n\r\n");
  c.send(bomb);  // the server may stop reading before the end; then the send fails
  const std::string reply = c.read_reply(30000ms);
  EXPECT_EQ(status_of(reply), 413) << reply.substr(0, 400);
  EXPECT_NE(body_of(reply).find("after decoding"), std::string::npos) << reply;
  EXPECT_LT(peak_rss_bytes(server_.pid()), kRssBound);
  auto client = server_.client();
  auto live = client.Get("/livez");
  ASSERT_TRUE(live);
  EXPECT_EQ(live->status, 200);
}

TEST_F(BodyLimits, AnEndlessChunkedBodyIsCutAtTheLimitWith413) {
  RawConnection c(server_.port());
  ASSERT_TRUE(c.connected());
  ASSERT_TRUE(c.send("POST /v1/motion HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                     "Transfer-Encoding: chunked\r\n\r\n"));
  const std::string chunk = "10000\r\n" + std::string(0x10000, ' ') + "\r\n";  // 64 KiB of JSON whitespace
  std::size_t sent = 0;
  // Up to 2 GiB, stopping as soon as the server answers or stops reading.
  while (sent < (std::size_t(2) << 30) && !c.readable(0ms) && c.send(chunk)) sent += 0x10000;
  const std::string reply = c.read_reply(30000ms);
  EXPECT_EQ(status_of(reply), 413) << reply.substr(0, 400);
  EXPECT_LT(sent, std::size_t(64) << 20) << "the server kept reading far past the limit";
  EXPECT_LT(peak_rss_bytes(server_.pid()), kRssBound);
}

TEST_F(BodyLimits, ACompressedBodyWithinTheLimitIsReadAsItsDecodedJson) {
  // The decoded case is what counts: a gzip body is answered like the plain one.
  const std::string plain = minimal_case().dump();
  z_stream z{};
  ASSERT_EQ(deflateInit2(&z, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY), Z_OK);
  std::string gz(plain.size() + 1024, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(plain.data()));
  z.avail_in = static_cast<uInt>(plain.size());
  z.next_out = reinterpret_cast<Bytef*>(gz.data());
  z.avail_out = static_cast<uInt>(gz.size());
  ASSERT_EQ(deflate(&z, Z_FINISH), Z_STREAM_END);
  gz.resize(z.total_out);
  deflateEnd(&z);
  auto c = server_.client();
  auto a = c.Post("/v1/resonance", plain, "application/json");
  auto b = c.Post("/v1/resonance", {{"Content-Encoding", "gzip"}}, gz, "application/json");
  ASSERT_TRUE(a);
  ASSERT_TRUE(b);
  EXPECT_EQ(a->status, 200) << a->body;
  EXPECT_EQ(b->status, a->status) << b->body;
  EXPECT_EQ(json::parse(b->body)["provenance"]["request_sha256"], json::parse(a->body)["provenance"]["request_sha256"]);
}

}  // namespace
}  // namespace rollres::testing
