// POST /v1/import/openrocket (docs/service.md, "Importing OpenRocket designs"): the HTTP
// forms of an import request, parsed here and handed to api::import_openrocket on a worker.
// - the .ork alone as the raw body: Content-Type application/zip, application/octet-stream
//   (or application/xml for an uncompressed design);
// - the .ork with a RASP motor: multipart/form-data with the parts `design` and `motor`.
// Options are query parameters in both forms: simulation, trajectory, stages_attached,
// roll_model (api/import_openrocket.hpp).
#pragma once

namespace httplib {
class Server;
}

namespace rollres::server {

struct ServerState;
void install_import_routes(httplib::Server& svr, ServerState& state);

}  // namespace rollres::server
