#!/usr/bin/env bash
# Makes a DDS Security directory for tweezers with openssl: a test CA (identity and
# permissions CA in one), an ECDSA P-256 certificate and key for every identity that
# config/security/permissions.xml grants, and the governance and permissions documents
# signed (S/MIME) by the CA. The nodes load it with --security DIR or
# $TWEEZERS_SECURITY_DIR (runtime/security.hpp). See config/security/README.md.
#
#   scripts/make_security.sh OUT_DIR [--days N] [--ca-name NAME]
#                            [--governance FILE] [--permissions FILE]
#
# OUT_DIR must not exist or be empty. It holds private keys (mode 600, the directory
# 700): never commit it. The CA's own key (ca.key.pem) stays there too, so more
# identities can be signed later; on a real cell keep it off the machines.
set -euo pipefail

usage() {
  sed -n '2,13p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
}

die() {
  echo "make_security.sh: $*" >&2
  exit 2
}

src_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/config/security"
out=""
days=365
ca_name="tweezers test CA"
governance="$src_dir/governance.xml"
permissions="$src_dir/permissions.xml"
while (($#)); do
  case "$1" in
    -h | --help)
      usage
      exit 0
      ;;
    --days)
      [[ $# -ge 2 && "$2" =~ ^[1-9][0-9]*$ ]] || die "--days needs a positive whole number"
      days="$2"
      shift 2
      ;;
    --ca-name)
      [[ $# -ge 2 && -n "$2" && "$2" != */* ]] || die "--ca-name needs a name without '/'"
      ca_name="$2"
      shift 2
      ;;
    --governance)
      [[ $# -ge 2 ]] || die "--governance needs a file"
      governance="$2"
      shift 2
      ;;
    --permissions)
      [[ $# -ge 2 ]] || die "--permissions needs a file"
      permissions="$2"
      shift 2
      ;;
    -*) die "unknown option '$1' (see --help)" ;;
    *)
      [[ -z "$out" ]] || die "one OUT_DIR only ('$out' and '$1' given)"
      out="$1"
      shift
      ;;
  esac
done
[[ -n "$out" ]] || {
  usage >&2
  exit 2
}
command -v openssl >/dev/null || die "openssl is not installed (Debian package openssl)"
[[ -f "$governance" ]] || die "governance document '$governance' does not exist"
[[ -f "$permissions" ]] || die "permissions document '$permissions' does not exist"
if [[ -e "$out" ]]; then
  [[ -d "$out" ]] || die "'$out' exists and is not a directory"
  [[ -z "$(ls -A "$out")" ]] || die "'$out' is not empty (refusing to overwrite keys)"
fi

# The identities are the grants' names; each grant's subject must be the certificate's.
mapfile -t identities < <(sed -n 's/.*<grant name="\([^"]*\)".*/\1/p' "$permissions")
((${#identities[@]})) || die "$permissions: no <grant name=\"...\"> found"
for id in "${identities[@]}"; do
  [[ "$id" =~ ^[A-Za-z0-9_][A-Za-z0-9_.-]*$ ]] || die "$permissions: grant name '$id' is not a file-safe identity"
done

governance="$(realpath "$governance")"
permissions="$(realpath "$permissions")"
umask 077
mkdir -p "$out"
chmod 700 "$out"
cd "$out"
work="$(mktemp -d "${TMPDIR:-/tmp}/make_security.XXXXXX")"
trap 'rm -rf "$work"' EXIT

quiet() {
  local log="$work/openssl.log"
  if ! "$@" >"$log" 2>&1; then
    echo "make_security.sh: failed: $*" >&2
    cat "$log" >&2
    exit 1
  fi
}

# The CA: self-signed, ECDSA P-256 with SHA-256 (what PKI-DH accepts besides RSA).
quiet openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out ca.key.pem
quiet openssl req -x509 -new -key ca.key.pem -sha256 -days "$((days + 1))" \
  -subj "/O=tweezers/CN=$ca_name" -out ca.cert.pem \
  -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature"
cp ca.cert.pem identity_ca.pem
cp ca.cert.pem permissions_ca.pem

printf 'basicConstraints=critical,CA:FALSE\nkeyUsage=critical,digitalSignature,keyAgreement\n' \
  >"$work/leaf.ext"
for id in "${identities[@]}"; do
  quiet openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$id.key.pem"
  quiet openssl req -new -key "$id.key.pem" -subj "/O=tweezers/CN=$id" -out "$work/$id.csr"
  quiet openssl x509 -req -in "$work/$id.csr" -CA ca.cert.pem -CAkey ca.key.pem \
    -CAcreateserial -CAserial "$work/ca.srl" -days "$days" -sha256 \
    -extfile "$work/leaf.ext" -out "$id.cert.pem"
  subject="$(openssl x509 -in "$id.cert.pem" -noout -subject -nameopt RFC2253)"
  subject="${subject#subject=}"
  grep -q "<subject_name>${subject}</subject_name>" "$permissions" ||
    die "$permissions: no grant has subject '$subject' (the certificate of '$id')"
done

# The documents, signed in clear-text S/MIME as Access-Permissions reads them.
quiet openssl smime -sign -text -in "$governance" -out governance.p7s \
  -signer ca.cert.pem -inkey ca.key.pem
quiet openssl smime -sign -text -in "$permissions" -out permissions.p7s \
  -signer ca.cert.pem -inkey ca.key.pem
for doc in governance.p7s permissions.p7s; do
  quiet openssl smime -verify -in "$doc" -CAfile permissions_ca.pem -out /dev/null
done
chmod 644 ./*.cert.pem identity_ca.pem permissions_ca.pem governance.p7s permissions.p7s
chmod 600 ./*.key.pem

echo "make_security.sh: $out: CA '$ca_name', ${#identities[@]} identities (${identities[*]}), valid $days days"
