// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The station's seal (docs/archive.md, "Signed tests"): an Ed25519 key pair (libsodium, Debian
// libsodium-dev). With a key configured, every version and void mark the archive saves is signed
// over its canonical JSON (the bytes its SHA-256 is of); verify checks every signature and names
// the signer by the public key's fingerprint.
//
// The key file is text: "BrakeLab station key (Ed25519)", then "public: <64 hex>" and "secret:
// <128 hex>". It is written readable by its owner only, and refused on load when anyone else may
// read or write it, or when it belongs to another user. KEYFILE.pub holds the public part.

#include "core/archive/archive_error.h"
#include "core/report/inspection_record.h"

#include <QByteArray>
#include <QString>

namespace brakelab::archive {

class StationKey
{
public:
    /// A new key pair.
    static ArchiveResult<StationKey> generate();
    /// Reads a key file (checked: owner-only, this user's).
    static ArchiveResult<StationKey> load(const QString &path);
    /// Writes the key file (mode 0600; an existing file is not replaced) and KEYFILE.pub.
    std::optional<ArchiveError> save(const QString &path) const;

    QByteArray publicKey() const { return m_public; } ///< 32 bytes
    QString fingerprint() const { return fingerprintOf(m_public); }
    /// Ed25519 signature (64 bytes) of `message`.
    QByteArray sign(QByteArrayView message) const;

    /// "SHA256:" and the first 16 bytes of the SHA-256 of the public key, hex in pairs joined by
    /// ':' (what the record prints and verify reports).
    static QString fingerprintOf(const QByteArray &publicKey);
    static bool verify(const QByteArray &publicKey, QByteArrayView message,
                       const QByteArray &signature);

private:
    QByteArray m_public;
    QByteArray m_secret;
};

/// Seals a record with the station key: RecordSeal over record.signedBytes().
void sealRecord(core::InspectionRecord &record, const StationKey &key);
/// Whether a record's seal is the station key's signature over the record as embedded.
bool sealVerifies(const core::EmbeddedRecord &record);

} // namespace brakelab::archive
