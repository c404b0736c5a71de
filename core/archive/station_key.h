// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The station's seal (docs/archive.md, "Signed tests"): an Ed25519 key pair (libsodium, Debian
// libsodium-dev). With a key configured, every version and void mark the archive saves is signed
// over its canonical JSON (the bytes its SHA-256 is of); verify checks every signature and names
// the signer by the public key's fingerprint.
//
// The key at rest (docs/archive.md, "The station key at rest"; ISO/IEC 17025 7.11.3: the means
// that make a record the station's are protected from unauthorised access). The key file is text,
// written readable by its owner only, and refused on load when anyone else may read or write it,
// or when it belongs to another user. KEYFILE.pub holds the public part. Format 2 keeps the
// secret key encrypted under a passphrase:
//
//     BrakeLab station key (Ed25519)
//     format: 2
//     public: <64 hex: the Ed25519 public key>
//     fingerprint: SHA256:<16 bytes of the SHA-256 of the public key, hex pairs joined by ':'>
//     kdf: argon2id13
//     opslimit: <crypto_pwhash opslimit, decimal>
//     memlimit: <crypto_pwhash memlimit in bytes, decimal>
//     salt: <32 hex: crypto_pwhash_SALTBYTES random bytes>
//     nonce: <48 hex: crypto_secretbox_NONCEBYTES random bytes>
//     ciphertext: <160 hex: crypto_secretbox_easy of the 64-byte secret key>
//     check: <64 hex: BLAKE2b-256 (crypto_generichash) of every byte above this line>
//
// crypto_pwhash (Argon2id 1.3) derives the 32-byte key of crypto_secretbox (XSalsa20-Poly1305)
// from the passphrase (UTF-8) and the salt with the file's own limits; keygen writes libsodium's
// "moderate" ones (opslimit 3, memlimit 256 MiB: about a second and 256 MiB per derivation). The
// check line is no secret and no protection (anyone can compute it again): it only tells a file
// damaged on disk ("damaged") from a wrong passphrase (the secretbox's tag refuses both). After
// decryption the secret key's second half must be the public key of the file.
//
// Format 1, the earlier one, holds the secret key in clear: "BrakeLab station key (Ed25519)",
// "public: <64 hex>", "secret: <128 hex>". It still loads; the caller says once that it should be
// protected (keygen --protect, protect()).
//
// The secret key, the derived key and the decrypted bytes live in sodium_malloc'd memory (locked,
// guard pages, wiped by sodium_free when the last copy of the key goes).

#include "core/archive/archive_error.h"
#include "core/report/inspection_record.h"

#include <QByteArray>
#include <QString>

#include <memory>
#include <optional>

namespace brakelab::archive {

/// The cost of deriving the key of a passphrase (crypto_pwhash, Argon2id).
struct KeyDerivationLimits {
    quint64 opslimit = 0;
    quint64 memlimit = 0; ///< bytes

    /// libsodium's "moderate" limits: what keygen writes.
    static KeyDerivationLimits moderate();
    /// libsodium's least limits: for tests only (a derivation in microseconds, no protection).
    static KeyDerivationLimits leastForTests();
    bool operator==(const KeyDerivationLimits &) const = default;
};

/// What a key file says without its passphrase (checked as load does: owner-only, this user's).
struct StationKeyFileInfo {
    QByteArray publicKey;
    QString fingerprint;
    bool isProtected = false; ///< format 2: the secret key is encrypted
    KeyDerivationLimits limits; ///< format 2: the file's limits
};

class StationKey
{
public:
    /// The fewest characters of a passphrase.
    static constexpr int kMinPassphraseChars = 8;

    /// A new key pair.
    static ArchiveResult<StationKey> generate();
    /// Reads a key file (checked: owner-only, this user's). A protected one needs its passphrase:
    /// StationKeyPassphraseNeeded (PasswordNeeded) without, StationKeyWrongPassphrase
    /// (PermissionDenied) with a wrong one, StationKeyDamaged when its bytes were changed. A file
    /// of format 1 loads without one (isProtected() false on the key).
    static ArchiveResult<StationKey> load(const QString &path,
                                          const std::optional<QByteArray> &passphrase = {});
    /// The public part and the format of a key file, without its passphrase.
    static ArchiveResult<StationKeyFileInfo> inspect(const QString &path);
    /// Whether the key file is of format 2 (false also when it cannot be read).
    static bool isProtected(const QString &path);

    /// Writes the key file of format 2 under `passphrase` (mode 0600; an existing file is not
    /// replaced) and KEYFILE.pub. StationKeyPassphraseTooShort below kMinPassphraseChars.
    std::optional<ArchiveError> save(const QString &path, const QByteArray &passphrase,
                                     const KeyDerivationLimits &limits
                                     = KeyDerivationLimits::moderate()) const;
    /// Writes the key file of format 1 (secret in clear) and KEYFILE.pub: the earlier kind, for
    /// the tests of its migration. BrakeLab itself never writes it.
    std::optional<ArchiveError> saveUnprotected(const QString &path) const;
    /// Rewrites a key file of format 1 in format 2 under `passphrase` (StationKeyAlreadyProtected
    /// when it is protected already). The public key and KEYFILE.pub stay as they are.
    static std::optional<ArchiveError> protect(const QString &path, const QByteArray &passphrase,
                                               const KeyDerivationLimits &limits
                                               = KeyDerivationLimits::moderate());
    /// Rewrites a protected key file under `newPassphrase` (a new salt and nonce), after `old`
    /// opened it.
    static std::optional<ArchiveError> changePassphrase(const QString &path, const QByteArray &old,
                                                        const QByteArray &newPassphrase,
                                                        const KeyDerivationLimits &limits
                                                        = KeyDerivationLimits::moderate());
    /// Whether a new passphrase typed twice may be used: StationKeyPassphraseMismatch when the two
    /// differ, StationKeyPassphraseTooShort when it has fewer than kMinPassphraseChars characters.
    static std::optional<ArchiveError> checkNewPassphrase(const QByteArray &first,
                                                          const QByteArray &second);

    QByteArray publicKey() const { return m_public; } ///< 32 bytes
    QString fingerprint() const { return fingerprintOf(m_public); }
    /// Whether the file it was loaded from is protected (false for a generated key).
    bool isProtected() const { return m_protected; }
    /// Ed25519 signature (64 bytes) of `message`.
    QByteArray sign(QByteArrayView message) const;

    /// "SHA256:" and the first 16 bytes of the SHA-256 of the public key, hex in pairs joined by
    /// ':' (what the record prints and verify reports).
    static QString fingerprintOf(const QByteArray &publicKey);
    static bool verify(const QByteArray &publicKey, QByteArrayView message,
                       const QByteArray &signature);

    /// The secret key's memory (sodium_malloc'd; shared by the copies of a key, wiped with the
    /// last).
    struct Secret;

private:
    std::optional<ArchiveError> write(const QString &path, const QByteArray &passphrase,
                                      const KeyDerivationLimits &limits, bool replace) const;
    /// KEYFILE.pub: the public key and its fingerprint.
    std::optional<ArchiveError> writePublic(const QString &path) const;

    QByteArray m_public;
    std::shared_ptr<const Secret> m_secret;
    bool m_protected = false;
};

/// Seals a record with the station key: RecordSeal over record.signedBytes().
void sealRecord(core::InspectionRecord &record, const StationKey &key);
/// Whether a record's seal is the station key's signature over the record as embedded.
bool sealVerifies(const core::EmbeddedRecord &record);

} // namespace brakelab::archive
