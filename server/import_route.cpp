#include "server/import_route.hpp"

#include <httplib.h>

#include <map>
#include <optional>
#include <memory>
#include <string>

#include "api/errors.hpp"
#include "api/import_openrocket.hpp"
#include "api/json_reader.hpp"
#include "server/http_negotiation.hpp"
#include "server/parse_integer.hpp"
#include "server/replies.hpp"
#include "server/request_context.hpp"
#include "server/routes.hpp"
#include "server/routes_internal.hpp"

namespace rollres::server {
namespace {

using api::ApiError;
using api::ErrorCode;
using httplib::Request;
using httplib::Response;

constexpr std::size_t kMaxParts = 8;
constexpr const char* kPath = "/v1/import/openrocket";

// The media type without its parameters, lower case.
std::string media_type(const std::string& content_type) {
  std::string m = content_type.substr(0, content_type.find(';'));
  while (!m.empty() && (m.back() == ' ' || m.back() == '\t')) m.pop_back();
  for (char& c : m) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return m;
}

bool raw_design_type(const std::string& m) {
  return m == "application/zip" || m == "application/octet-stream" || m == "application/x-zip-compressed" ||
         m == "application/xml" || m == "text/xml";
}

// A problem naming the part or option at `pointer` (none: the request as a whole).
[[noreturn]] void refuse(ErrorCode code, const std::string& pointer, const std::string& sentence) {
  if (pointer.empty()) throw ApiError(code, sentence);
  throw ApiError(code, sentence, {{pointer, sentence}});
}

api::ImportOptions read_options(const Request& req) {
  api::ImportOptions o;
  for (const auto& [name, value] : req.params) {
    if (name == "simulation") o.simulation = value;
    else if (name == "trajectory") o.trajectory = value;
    else if (name == "roll_model") o.roll_model = value;
    else if (name == "stages_attached") {
      const auto n = parse_integer(value, 0, 64);
      if (!n) refuse(ErrorCode::invalid_case, "/options/stages_attached", "the query parameter 'stages_attached' is '" + value + "'; it must be an integer from 0 to 64");
      o.stages_attached = *n;
    } else {
      refuse(ErrorCode::invalid_case, "/options/" + api::escape_pointer(name),
             "the query parameter '" + name + "' is not known (simulation, trajectory, stages_attached, roll_model)");
    }
  }
  return o;
}

struct Upload {
  std::string design, motor, design_name = "design.ork", motor_name;
};

// The parts of a multipart body, by name; each part's bytes count against the body limit.
Upload read_multipart(const httplib::ContentReader& read, std::size_t limit, Response& res) {
  std::map<std::string, std::string> parts, names;
  std::string* current = nullptr;  // null: a part past the limit or repeated, drained unread
  bool too_many = false;
  std::size_t total = 0;  // decoded bytes, against --max-body-bytes
  const bool ok = read(
      [&](const httplib::MultipartFormData& f) {
        current = nullptr;
        if (parts.size() >= kMaxParts || parts.count(f.name)) {
          too_many = true;
          return true;
        }
        current = &parts[f.name];
        names[f.name] = f.filename;
        return true;
      },
      [&](const char* data, std::size_t n) {
        total += n;
        if (total > limit) return false;
        if (current) current->append(data, n);
        return true;
      });
  if (too_many) refuse(ErrorCode::invalid_case, "", "the multipart body repeats a part or has more than 8 parts; send `design` and, optionally, `motor`");
  if (!ok) {
    close_after_reply(res);
    if (res.status == 413 || total > limit || this_request().body_over_limit)
      refuse(ErrorCode::payload_too_large, "", "the request body is larger than the limit (--max-body-bytes)");
    refuse(ErrorCode::malformed_json, "", "the multipart body could not be read");
  }
  Upload u;
  for (auto& [name, bytes] : parts) {
    if (name == "design") u.design = std::move(bytes), u.design_name = names[name].empty() ? u.design_name : names[name];
    else if (name == "motor") u.motor = std::move(bytes), u.motor_name = names[name];
    else refuse(ErrorCode::invalid_case, "/" + name, "the part '" + name + "' is not known: send `design` (the .ork) and, optionally, `motor` (a RASP .eng)");
  }
  if (!parts.count("design")) refuse(ErrorCode::invalid_case, "/design", "the multipart body has no `design` part (the .ork file)");
  if (parts.count("motor") && u.motor.empty()) refuse(ErrorCode::invalid_case, "/motor", "the `motor` part is empty");
  return u;
}

// The whole body is read (so that keep-alive stays in step) before it is judged.
// Counted against --max-body-bytes after decoding (routes_internal.hpp, read_body).
std::optional<Upload> read_upload(const Request& req, const httplib::ContentReader& read, std::size_t limit,
                                  Response& res) {
  if (req.is_multipart_form_data()) return read_multipart(read, limit, res);
  Upload u;
  auto body = read_body(req, read, limit, res);
  if (!body) return std::nullopt;
  u.design = std::move(*body);
  if (!raw_design_type(media_type(req.get_header_value("Content-Type"))))
    refuse(ErrorCode::unsupported_media, "",
           "the body is '" + req.get_header_value("Content-Type") +
               "'; send the .ork as application/zip (or application/octet-stream), or multipart/form-data with the parts `design` and `motor`");
  return u;
}

}  // namespace

void install_import_routes(httplib::Server& svr, ServerState& st) {
  svr.Post(kPath, [&st](const Request& req, Response& res, const httplib::ContentReader& read) {
    auto read_in = read_upload(req, read, st.config.max_body_bytes, res);
    if (!read_in) return;
    auto upload = std::make_shared<Upload>(std::move(*read_in));
    const auto format = negotiate(req.get_header_value("Accept"));
    const api::ImportOptions options = read_options(req);
    if (!format || *format != api::Format::json)
      refuse(ErrorCode::not_acceptable, "", "Accept '" + req.get_header_value("Accept") + "': the import answers application/json only");
    run_on_worker(
        st,
        [upload, options](const api::RunContext&) {
          api::ImportInput in;
          in.design = upload->design;
          in.motor = upload->motor;
          in.design_name = upload->design_name;
          in.motor_name = upload->motor_name;
          return api::import_openrocket(in, options);
        },
        res);
  });
}

}  // namespace rollres::server
