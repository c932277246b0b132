#pragma once
// Checks one identity's DDS Security files the way Fast DDS 2.9's builtin plugins read
// them, before the participant exists. The plugins refuse a bad file only by failing to
// create the participant ("cannot create a DDS participant"), naming nothing; this names
// the file and what is wrong with it.
#include <string>

#include "runtime/security.hpp"

namespace tweezers::runtime {

// Throws RuntimeError naming the first bad file and why: a certificate that is not PEM or
// does not verify against the identity CA (another CA, expired, not yet valid), a private
// key that is not PEM, is encrypted or is not the certificate's, a governance or
// permissions document that is not S/MIME signed by the permissions CA (PKCS#7 with the
// CA's own certificate, as Access-Permissions checks it) or holds no well-formed XML,
// and a permissions document without a grant for the certificate's subject or whose grant
// is outside its validity at `now_s` (seconds since the epoch, UTC).
void check_security_files(const SecurityFiles& files, long long now_s);

// The certificate's subject as the permissions' subject_name compares it (RFC 2253,
// "CN=servo,O=tweezers").
std::string certificate_subject(const std::string& certificate_path);

}  // namespace tweezers::runtime
