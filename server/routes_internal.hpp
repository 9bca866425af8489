// Internal to the routes (server/routes*.cpp): each file installs its own group.
#pragma once

#include <httplib.h>

#include <cstddef>
#include <optional>
#include <string>

#include "server/routes.hpp"

namespace rollres::server {

void install_analysis_routes(httplib::Server& svr, ServerState& st);
void install_job_routes(httplib::Server& svr, ServerState& st);
void install_operation_routes(httplib::Server& svr, ServerState& st);

// The body through httplib's content reader, decoded (gzip, deflate, br) and counted as it
// arrives: past `limit` decoded bytes the read stops with a 413 and the connection closes.
// nullopt when the body was refused (the reply is set).
std::optional<std::string> read_body(const httplib::Request& req, const httplib::ContentReader& read,
                                     std::size_t limit, httplib::Response& res);
// The 404 or the 405 (with Allow) for a method and path that no route takes.
void wrong_route(const httplib::Request& req, httplib::Response& res);
// Cancels a job (DELETE /v1/jobs/{id}).
void delete_job(ServerState& st, const std::string& id, httplib::Response& res);

}  // namespace rollres::server
