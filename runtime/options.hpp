#pragma once
// The command-line options every node shares (--config, --domain, --qos, --log-level,
// --name) and the glue from them to NodeOptions and a Logger.
#include <string>

#include "common/cli.hpp"
#include "common/log.hpp"
#include "runtime/node.hpp"

namespace tweezers::runtime {

// default_config may be "" when the node has no configuration file. shared_memory is the
// node's default for --shared-memory (NodeOptions::shared_memory).
void add_node_options(common::Cli& cli, const std::string& default_name,
                      const std::string& default_config, bool shared_memory = true);

// Reads --name, --domain (or $TWEEZERS_DOMAIN), --qos, --shared-memory. Throws
// common::CliError.
NodeOptions node_options(const common::Cli& cli);

// Applies --log-level (or $TWEEZERS_LOG_LEVEL) to log. Throws common::CliError.
void configure_logger(const common::Cli& cli, common::Logger& log);

}  // namespace tweezers::runtime
