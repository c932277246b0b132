#include "runtime/security_check.hpp"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>
#include <tinyxml2.h>

#include <ctime>
#include <iomanip>
#include <memory>
#include <sstream>

#include "runtime/node.hpp"

namespace tweezers::runtime {

namespace {

struct BioFree {
  void operator()(BIO* b) const { BIO_free(b); }
};
struct X509Free {
  void operator()(X509* c) const { X509_free(c); }
};
struct KeyFree {
  void operator()(EVP_PKEY* k) const { EVP_PKEY_free(k); }
};
struct Pkcs7Free {
  void operator()(PKCS7* p) const { PKCS7_free(p); }
};
struct StoreFree {
  void operator()(X509_STORE* s) const { X509_STORE_free(s); }
};
struct StoreCtxFree {
  void operator()(X509_STORE_CTX* c) const { X509_STORE_CTX_free(c); }
};
struct StackFree {
  void operator()(STACK_OF(X509) * s) const { sk_X509_free(s); }
};
using Bio = std::unique_ptr<BIO, BioFree>;
using Cert = std::unique_ptr<X509, X509Free>;

// What OpenSSL said last, and its queue emptied.
std::string openssl_reason() {
  std::string out;
  while (const unsigned long e = ERR_get_error()) {
    char buf[256];
    ERR_error_string_n(e, buf, sizeof buf);
    out = buf;
  }
  return out.empty() ? "no reason given" : out;
}

[[noreturn]] void refuse(const std::string& path, const std::string& what, const std::string& why) {
  ERR_clear_error();
  throw RuntimeError("DDS Security: " + path + " (" + what + ") " + why);
}

Bio open_file(const std::string& path, const std::string& what) {
  Bio bio(BIO_new_file(path.c_str(), "r"));
  if (!bio) refuse(path, what, "cannot be opened: " + openssl_reason());
  return bio;
}

std::string bio_text(BIO* bio) {
  char* data = nullptr;
  const long n = BIO_get_mem_data(bio, &data);
  return n > 0 ? std::string(data, static_cast<std::size_t>(n)) : std::string();
}

Cert load_certificate(const std::string& path, const std::string& what) {
  Bio bio = open_file(path, what);
  Cert cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!cert) refuse(path, what, "is not a PEM certificate: " + openssl_reason());
  return cert;
}

std::string time_text(const ASN1_TIME* t) {
  Bio bio(BIO_new(BIO_s_mem()));
  ASN1_TIME_print(bio.get(), t);
  return bio_text(bio.get());
}

// A CA's own certificate is taken as it is (the plugins do not chain it): only its dates.
void check_ca_dates(X509* ca, const std::string& path, const std::string& what) {
  if (X509_cmp_current_time(X509_get0_notAfter(ca)) < 0)
    refuse(path, what, "expired on " + time_text(X509_get0_notAfter(ca)));
  if (X509_cmp_current_time(X509_get0_notBefore(ca)) > 0)
    refuse(path, what, "is not valid before " + time_text(X509_get0_notBefore(ca)));
}

void verify_against(X509* cert, X509* ca, const SecurityFiles& f) {
  std::unique_ptr<X509_STORE, StoreFree> store(X509_STORE_new());
  std::unique_ptr<X509_STORE_CTX, StoreCtxFree> ctx(X509_STORE_CTX_new());
  if (!store || !ctx || X509_STORE_add_cert(store.get(), ca) != 1 ||
      X509_STORE_CTX_init(ctx.get(), store.get(), cert, nullptr) != 1) {
    refuse(f.certificate, "certificate of identity '" + f.identity + "'",
           "cannot be checked: " + openssl_reason());
  }
  if (X509_verify_cert(ctx.get()) != 1) {
    refuse(f.certificate, "certificate of identity '" + f.identity + "'",
           "does not verify against the identity CA " + f.identity_ca + ": " +
               X509_verify_cert_error_string(X509_STORE_CTX_get_error(ctx.get())));
  }
}

// No passphrase prompt: a node has no terminal to ask on, and the plugins none to give.
int no_passphrase(char*, int, int, void*) {
  return -1;
}

void check_private_key(X509* cert, const SecurityFiles& f) {
  const std::string what = "private key of identity '" + f.identity + "'";
  Bio bio = open_file(f.private_key, what);
  std::unique_ptr<EVP_PKEY, KeyFree> key(
      PEM_read_bio_PrivateKey(bio.get(), nullptr, no_passphrase, nullptr));
  if (!key) refuse(f.private_key, what, "is not an unencrypted PEM private key");
  if (X509_check_private_key(cert, key.get()) != 1)
    refuse(f.private_key, what, "is not the key of " + f.certificate);
}

// The signed text of an S/MIME document, verified as Access-Permissions does: signed by
// the permissions CA's own certificate, whatever certificates the document carries.
std::string signed_text(const std::string& path, const std::string& what, X509* ca,
                        const std::string& ca_path) {
  Bio bio = open_file(path, what);
  BIO* content_raw = nullptr;
  std::unique_ptr<PKCS7, Pkcs7Free> p7(SMIME_read_PKCS7(bio.get(), &content_raw));
  Bio content(content_raw);
  if (!p7) {
    refuse(path, what,
           "is not an S/MIME signed document (scripts/make_security.sh signs it): " +
               openssl_reason());
  }
  std::unique_ptr<STACK_OF(X509), StackFree> signers(sk_X509_new_null());
  Bio out(BIO_new(BIO_s_mem()));
  if (!signers || !out || sk_X509_push(signers.get(), ca) == 0 ||
      PKCS7_verify(p7.get(), signers.get(), nullptr, content.get(), out.get(),
                   PKCS7_TEXT | PKCS7_NOVERIFY | PKCS7_NOINTERN) != 1) {
    refuse(path, what, "is not signed by the permissions CA " + ca_path + ": " + openssl_reason());
  }
  return bio_text(out.get());
}

void parse_xml(tinyxml2::XMLDocument& doc, const std::string& text, const std::string& path,
               const std::string& what) {
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    refuse(path, what,
           "holds no well-formed XML (signed text line " + std::to_string(doc.ErrorLineNum()) +
               ": " + doc.ErrorStr() + ")");
  }
}

// RFC 2253 names compared without the spaces around ',' and '=' (the plugins' comparison
// is attribute by attribute, in order).
std::string squeeze(const std::string& name) {
  std::string out;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (c == ' ' || c == '\t' || c == '\n') {
      const bool next_sep = i + 1 < name.size() && (name[i + 1] == ',' || name[i + 1] == '=');
      const bool prev_sep = !out.empty() && (out.back() == ',' || out.back() == '=');
      if (next_sep || prev_sep || out.empty()) continue;
    }
    out += c;
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == '\n')) out.pop_back();
  return out;
}

// "2024-01-01T00:00:00" as seconds since the epoch, UTC; -1 when it is not one.
long long xml_time(const char* text) {
  std::tm tm{};
  std::istringstream in(text != nullptr ? text : "");
  in >> std::get_time(&tm, "%Y-%m-%dT%H:%M:%S");
  return in.fail() ? -1 : static_cast<long long>(timegm(&tm));
}

const char* child_text(const tinyxml2::XMLElement* e, const char* name) {
  const tinyxml2::XMLElement* c = e != nullptr ? e->FirstChildElement(name) : nullptr;
  return c != nullptr && c->GetText() != nullptr ? c->GetText() : "";
}

void check_grant(const tinyxml2::XMLDocument& doc, const std::string& subject,
                 const SecurityFiles& f, long long now_s) {
  const std::string what = "signed permissions";
  const auto* dds = doc.FirstChildElement("dds");
  const auto* perms = dds != nullptr ? dds->FirstChildElement("permissions") : nullptr;
  if (perms == nullptr) refuse(f.permissions, what, "has no <dds><permissions>");
  for (const auto* g = perms->FirstChildElement("grant"); g; g = g->NextSiblingElement("grant")) {
    if (squeeze(child_text(g, "subject_name")) != squeeze(subject)) continue;
    const char* name = g->Attribute("name");
    const std::string grant = "grant '" + std::string(name != nullptr ? name : "") + "'";
    const auto* validity = g->FirstChildElement("validity");
    const long long from = xml_time(child_text(validity, "not_before"));
    const long long until = xml_time(child_text(validity, "not_after"));
    if (from < 0 || until < 0)
      refuse(f.permissions, what, grant + " has no <validity> of two YYYY-MM-DDThh:mm:ss times");
    if (now_s < from)
      refuse(f.permissions, what,
             grant + " is not valid before " + child_text(validity, "not_before"));
    if (now_s > until)
      refuse(f.permissions, what, grant + " expired at " + child_text(validity, "not_after"));
    return;
  }
  refuse(f.permissions, what,
         "has no grant for subject '" + subject + "' (the certificate " + f.certificate + ")");
}

std::string subject_of(X509* cert) {
  Bio bio(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(bio.get(), X509_get_subject_name(cert), 0, XN_FLAG_RFC2253);
  return bio_text(bio.get());
}

}  // namespace

std::string certificate_subject(const std::string& certificate_path) {
  return subject_of(load_certificate(certificate_path, "certificate").get());
}

void check_security_files(const SecurityFiles& f, long long now_s) {
  const Cert identity_ca = load_certificate(f.identity_ca, "identity CA certificate");
  check_ca_dates(identity_ca.get(), f.identity_ca, "identity CA certificate");
  const Cert cert = load_certificate(f.certificate, "certificate of identity '" + f.identity + "'");
  verify_against(cert.get(), identity_ca.get(), f);
  check_private_key(cert.get(), f);
  const Cert permissions_ca = load_certificate(f.permissions_ca, "permissions CA certificate");
  check_ca_dates(permissions_ca.get(), f.permissions_ca, "permissions CA certificate");

  tinyxml2::XMLDocument governance;
  parse_xml(governance,
            signed_text(f.governance, "signed governance", permissions_ca.get(), f.permissions_ca),
            f.governance, "signed governance");
  const auto* dds = governance.FirstChildElement("dds");
  if (dds == nullptr || dds->FirstChildElement("domain_access_rules") == nullptr)
    refuse(f.governance, "signed governance", "has no <dds><domain_access_rules>");

  tinyxml2::XMLDocument permissions;
  parse_xml(
      permissions,
      signed_text(f.permissions, "signed permissions", permissions_ca.get(), f.permissions_ca),
      f.permissions, "signed permissions");
  check_grant(permissions, subject_of(cert.get()), f, now_s);
}

}  // namespace tweezers::runtime
