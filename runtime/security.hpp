#pragma once
// DDS Security for a node (Fast DDS 2.9's builtin plugins: PKI-DH authentication,
// Access-Permissions access control, AES-GCM-GMAC cryptography). A security directory made
// by scripts/make_security.sh holds, for every node of a deployment:
//   identity_ca.pem      the CA that signs every identity certificate
//   permissions_ca.pem   the CA that signs the governance and permissions documents
//   governance.p7s       signed config/security/governance.xml
//   permissions.p7s      signed config/security/permissions.xml
//   <identity>.cert.pem, <identity>.key.pem   one per identity (sim, tracker, servo, ...)
// A node's identity is its node name unless told otherwise, so `--name servo` runs with
// the servo's certificate and permissions.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/cli.hpp"
#include "common/log.hpp"

namespace eprosima::fastdds::dds {
class DomainParticipantQos;
}

namespace tweezers::runtime {

struct SecurityOptions {
  std::string dir;       // "" = $TWEEZERS_SECURITY_DIR; both empty: security off
  std::string identity;  // "" = $TWEEZERS_SECURITY_IDENTITY, else the node's name
};

// The files one participant loads, as absolute paths.
struct SecurityFiles {
  std::string identity;
  std::string identity_ca;
  std::string certificate;
  std::string private_key;
  std::string permissions_ca;
  std::string governance;
  std::string permissions;
};

// Resolves the directory and the identity (options first, then the environment) and
// checks every file exists. nullopt when security is off; throws RuntimeError naming the
// directory, the identity and the missing file otherwise.
std::optional<SecurityFiles> resolve_security(const SecurityOptions& options,
                                              const std::string& node_name);

// The participant properties that turn the builtin plugins on with these files (as
// "file://" + absolute path: Fast DDS 2.9 strips exactly those 7 characters).
std::vector<std::pair<std::string, std::string>> security_properties(const SecurityFiles& files);

// Resolves and, when security is on, adds the properties to qos. Throws as
// resolve_security does.
void apply_security(eprosima::fastdds::dds::DomainParticipantQos& qos,
                    const SecurityOptions& options, const std::string& node_name,
                    common::Logger& log);

// --security DIR and --security-identity NAME on a node's command line.
void add_security_options(common::Cli& cli);
SecurityOptions security_options(const common::Cli& cli);

}  // namespace tweezers::runtime
