// `rollres worker`: runs job shards from a shared store without serving HTTP, so compute
// scales apart from the API (`rollres serve --workers 0`). Also the job-queue settings that
// `serve` and `worker` share.
#pragma once

#include <string>
#include <vector>

#include "server/config.hpp"
#include "server/jobs.hpp"

namespace rollres::server {

// The job manager's options from the command line. `serve`: synchronous requests get a
// reserved share of the workers; `worker`: every worker runs shards.
JobOptions job_options(const Config& config, bool serve);
// args are the words after "worker". Returns the process exit code.
int run_worker(const std::vector<std::string>& args);

}  // namespace rollres::server
