#include "runtime/security.hpp"

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>

#include "runtime/node.hpp"
#include "runtime/security_check.hpp"

namespace tweezers::runtime {

namespace {

std::string from_env(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr ? v : "";
}

// An identity names files in the directory: refuse anything that could leave it.
void check_identity(const std::string& identity) {
  if (identity.empty()) throw RuntimeError("DDS Security: the identity is empty");
  for (const char c : identity) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok || identity.front() == '.') {
      throw RuntimeError("DDS Security: identity '" + identity +
                         "' may hold only letters, digits, '_', '-' and '.' (not first)");
    }
  }
}

std::string require_file(const std::filesystem::path& dir, const std::string& name,
                         const std::string& identity, const char* what) {
  const std::filesystem::path p = dir / name;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec)) {
    throw RuntimeError("DDS Security: " + p.string() + " (" + what + " of identity '" + identity +
                       "') does not exist; make the directory with scripts/make_security.sh");
  }
  if (!std::ifstream(p).good()) {
    throw RuntimeError("DDS Security: " + p.string() + " (" + what + ") cannot be read");
  }
  return p.string();
}

}  // namespace

std::optional<SecurityFiles> resolve_security(const SecurityOptions& options,
                                              const std::string& node_name) {
  const std::string dir_text =
      !options.dir.empty() ? options.dir : from_env("TWEEZERS_SECURITY_DIR");
  if (dir_text.empty()) return std::nullopt;
  std::string identity = options.identity;
  if (identity.empty()) identity = from_env("TWEEZERS_SECURITY_IDENTITY");
  if (identity.empty()) identity = node_name;
  check_identity(identity);

  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path dir = fs::absolute(dir_text, ec);
  if (ec || !fs::is_directory(dir, ec)) {
    throw RuntimeError("DDS Security: directory '" + dir_text + "' does not exist");
  }
  SecurityFiles f;
  f.identity = identity;
  f.identity_ca = require_file(dir, "identity_ca.pem", identity, "identity CA certificate");
  f.certificate = require_file(dir, identity + ".cert.pem", identity, "certificate");
  f.private_key = require_file(dir, identity + ".key.pem", identity, "private key");
  f.permissions_ca =
      require_file(dir, "permissions_ca.pem", identity, "permissions CA certificate");
  f.governance = require_file(dir, "governance.p7s", identity, "signed governance");
  f.permissions = require_file(dir, "permissions.p7s", identity, "signed permissions");
  return f;
}

std::vector<std::pair<std::string, std::string>> security_properties(const SecurityFiles& f) {
  const std::string pki = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  return {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {pki + "identity_ca", "file://" + f.identity_ca},
      {pki + "identity_certificate", "file://" + f.certificate},
      {pki + "private_key", "file://" + f.private_key},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {access + "permissions_ca", "file://" + f.permissions_ca},
      {access + "governance", "file://" + f.governance},
      {access + "permissions", "file://" + f.permissions},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
}

void apply_security(eprosima::fastdds::dds::DomainParticipantQos& qos,
                    const SecurityOptions& options, const std::string& node_name,
                    common::Logger& log) {
  const auto files = resolve_security(options, node_name);
  if (!files) return;
  check_security_files(*files, static_cast<long long>(std::time(nullptr)));
  auto& props = qos.properties().properties();
  for (const auto& [name, value] : security_properties(*files)) props.emplace_back(name, value);
  log.info("DDS Security on: identity '%s', permissions %s", files->identity.c_str(),
           files->permissions.c_str());
}

void add_security_options(common::Cli& cli) {
  cli.option("security", "DIR",
             "DDS Security: authenticate, check permissions and encrypt with the files in DIR "
             "(scripts/make_security.sh; default: $TWEEZERS_SECURITY_DIR, else off)");
  cli.option("security-identity", "NAME",
             "identity whose certificate and key DIR holds (default: "
             "$TWEEZERS_SECURITY_IDENTITY, else the node name)");
  cli.environment("TWEEZERS_SECURITY_DIR", "DDS Security directory when --security is not given")
      .environment("TWEEZERS_SECURITY_IDENTITY", "DDS Security identity when not given");
}

SecurityOptions security_options(const common::Cli& cli) {
  return {.dir = cli.get_or("security", ""), .identity = cli.get_or("security-identity", "")};
}

}  // namespace tweezers::runtime
