// server/http_head: the framing guard's verdicts on request heads, rule by rule (RFC 9112
// sections 2-3 and 6).
#include <gtest/gtest.h>

#include "server/http_head.hpp"

namespace rollres::server {
namespace {

HeadVerdict check(const std::string& fields, const std::string& line = "POST /v1/motion HTTP/1.1") {
  return check_head(line + "\r\n" + fields + "\r\n", HeadLimits{});
}

TEST(HttpHead, FindsTheEndOfAHead) {
  EXPECT_EQ(head_length("GET / HTTP/1.1\r\nHost: x\r\n\r\nbody"), 27u);
  EXPECT_EQ(head_length("GET / HTTP/1.1\r\nHost: x\r\n"), std::string::npos);
  EXPECT_EQ(head_length("\r\n\r\nGET / HTTP/1.1\r\n\r\n"), 22u);  // empty lines before the request line
}

TEST(HttpHead, AcceptsTheUsualFramings) {
  HeadVerdict v = check("Host: x\r\nContent-Length: 42\r\n");
  EXPECT_EQ(v.status, 0) << v.detail;
  EXPECT_EQ(v.framing, BodyFraming::length);
  EXPECT_EQ(v.content_length, 42u);
  v = check("Host: x\r\nTransfer-Encoding: Chunked\r\n");
  EXPECT_EQ(v.status, 0) << v.detail;
  EXPECT_EQ(v.framing, BodyFraming::chunked);
  v = check("Host: x\r\n", "GET /livez HTTP/1.0");
  EXPECT_EQ(v.status, 0);
  EXPECT_EQ(v.framing, BodyFraming::none);
  EXPECT_EQ(check("Content-Length: 7\r\nContent-Length: 7\r\n").status, 0);  // repeated, equal
}

TEST(HttpHead, RefusesBrokenFramingAt400) {
  for (const char* f : {"Content-Length: -1", "Content-Length: 1e30", "Content-Length: ", "Content-Length: 0x10",
                        "Content-Length: 99999999999999999999", "Content-Length: 1\r\nContent-Length: 2",
                        "Transfer-Encoding: gzip, chunked", "Transfer-Encoding: chunked\r\nTransfer-Encoding: chunked",
                        "Transfer-Encoding: chunked\r\nContent-Length: 3"}) {
    const HeadVerdict v = check(std::string(f) + "\r\n");
    EXPECT_EQ(v.status, 400) << f;
    EXPECT_FALSE(v.detail.empty());
  }
  EXPECT_EQ(check("Transfer-Encoding: chunked\r\n", "POST / HTTP/1.0").status, 400);
}

TEST(HttpHead, RefusesWhatIsNotTextOrNotHttp) {
  EXPECT_EQ(check("Accept: \xff\r\nContent-Length: 0\r\n").status, 400);
  EXPECT_EQ(check("Accept: \xff\r\nContent-Length: 0\r\n").header, "Accept");
  EXPECT_EQ(check("X-A: a\x01" "b\r\nContent-Length: 0\r\n").status, 400);
  EXPECT_EQ(check("Bad Name: 1\r\nContent-Length: 0\r\n").status, 400);
  EXPECT_EQ(check(" folded\r\nContent-Length: 0\r\n").status, 400);
  EXPECT_EQ(check("X-A: 1\nContent-Length: 0\r\n").status, 400);  // a bare LF
  EXPECT_EQ(check("Content-Length: 0\r\n", "GET /\xff HTTP/1.1").status, 400);
  EXPECT_EQ(check("Content-Length: 0\r\n", "GET / HTTP/2.0").status, 400);
  EXPECT_EQ(check("Content-Length: 0\r\n", "GET  / HTTP/1.1").status, 400);
  EXPECT_EQ(check("X-Tab: a\tb\r\nX-Utf8: caf\xc3\xa9\r\nContent-Length: 0\r\n").status, 0);
}

TEST(HttpHead, SizesAndCountsPastTheirLimits) {
  HeadLimits small;
  small.max_headers = 3;
  small.max_body_bytes = 100;
  small.max_target_bytes = 20;
  small.max_header_bytes = 200;
  EXPECT_EQ(check_head("GET / HTTP/1.1\r\nA: 1\r\nB: 1\r\nC: 1\r\nD: 1\r\n\r\n", small).status, 431);
  EXPECT_EQ(check_head("GET / HTTP/1.1\r\nA: " + std::string(300, 'a') + "\r\n\r\n", small).status, 431);
  EXPECT_EQ(check_head("GET /" + std::string(30, 'a') + " HTTP/1.1\r\n\r\n", small).status, 414);
  EXPECT_EQ(check_head("POST / HTTP/1.1\r\nContent-Length: 101\r\n\r\n", small).status, 413);
  EXPECT_EQ(check_head("POST / HTTP/1.1\r\nContent-Length: 100\r\n\r\n", small).status, 0);
  EXPECT_EQ(check_head("POST / HTTP/1.1\r\nHost: x\r\n\r\n", small).status, 411);
  EXPECT_EQ(check_head("DELETE /v1/jobs/x HTTP/1.1\r\nHost: x\r\n\r\n", small).status, 0);  // a bodiless DELETE
}

// The connection layer drops Range this way: every field of that name, whatever its case
// and value, and nothing else (not a longer name, not the request line, not the blank line).
TEST(HttpHead, WithoutFieldDropsEveryFieldOfThatNameOnly) {
  EXPECT_EQ(without_field("\r\nGET /x:Range: HTTP/1.1\r\nrange: bytes=0-1\r\nHost: x\r\nX-Range: 1\r\n"
                          "Ranges: 2\r\nRANGE: lines=z\r\n\r\n",
                          "Range"),
            "\r\nGET /x:Range: HTTP/1.1\r\nHost: x\r\nX-Range: 1\r\nRanges: 2\r\n\r\n");
  const std::string none = "GET / HTTP/1.1\r\nHost: x\r\n\r\n";
  EXPECT_EQ(without_field(none, "Range"), none);
  // What is left is still a head that the guard accepts, with the same framing.
  const std::string post = "POST /v1/motion HTTP/1.1\r\nRange: bytes=0-1\r\nContent-Length: 2\r\n\r\n";
  const HeadVerdict v = check_head(without_field(post, "Range"), HeadLimits{});
  EXPECT_EQ(v.status, 0) << v.detail;
  EXPECT_EQ(v.content_length, 2u);
  EXPECT_EQ(head_length(without_field(post, "Range")), post.size() - 18);  // "Range: bytes=0-1\r\n"
}

}  // namespace
}  // namespace rollres::server
