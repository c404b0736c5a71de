// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Why the archive server's certificate did not verify, when libpq says only "certificate verify
// failed" (PostgreSQL 15 with OpenSSL 3 says the same for an unknown CA and for an expired
// certificate): a second, short TLS handshake of our own (PostgreSQL's SSLRequest, then OpenSSL
// with the station's CA certificate, no login, nothing sent), only to read OpenSSL's verdict.

#include "core/archive/server_address.h"

#include <optional>

namespace brakelab::archive {

/// True when the server's certificate is out of its validity period (expired or not valid yet),
/// false when it fails for another reason (not signed by the CA of sslrootcert) or verifies;
/// nullopt when the probe cannot tell (no TLS, no connection within a few seconds).
std::optional<bool> serverCertificateOutOfDate(const ServerAddress &address);

} // namespace brakelab::archive
