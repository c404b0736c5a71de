// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/archive/station_key.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

#include <sodium.h>
#include <unistd.h>

#include <new>

namespace brakelab::archive {

/// Bytes in sodium_malloc'd memory, wiped and released by sodium_free.
struct StationKey::Secret {
    explicit Secret(size_t n)
        : size(n)
        , data(static_cast<unsigned char *>(sodium_malloc(n)))
    {
        if (!data)
            throw std::bad_alloc();
    }
    ~Secret() { sodium_free(data); }
    Secret(const Secret &) = delete;
    Secret &operator=(const Secret &) = delete;

    size_t size;
    unsigned char *data;
};

namespace {
    const QByteArray kHeader = "BrakeLab station key (Ed25519)";
    constexpr size_t kKeyBytes = crypto_secretbox_KEYBYTES;
    constexpr size_t kCipherBytes = crypto_sign_SECRETKEYBYTES + crypto_secretbox_MACBYTES;

    using core::MessageCode;
    using Secret = StationKey::Secret;

    ArchiveError err(ArchiveErrorCode code, MessageCode message, QStringList args = {})
    {
        return ArchiveError::coded(code, message, std::move(args));
    }

    bool ready()
    {
        static const bool ok = sodium_init() >= 0;
        return ok;
    }

    /// A file's bytes, wiped when read (format 1 holds the secret in clear).
    struct WipedBytes {
        QByteArray bytes;
        ~WipedBytes()
        {
            if (!bytes.isEmpty())
                sodium_memzero(bytes.data(), size_t(bytes.size()));
        }
    };

    /// The fields of a key file, as views into its bytes (no copy of a secret).
    struct Fields {
        QByteArrayView header, format, pub, fingerprint, kdf, ops, mem, salt, nonce, cipher,
            secret, check;
        qsizetype checkAt = -1; ///< offset of the "check: " line
    };

    Fields parse(const QByteArray &bytes)
    {
        Fields f;
        qsizetype at = 0;
        bool first = true;
        while (at < bytes.size()) {
            qsizetype end = bytes.indexOf('\n', at);
            if (end < 0)
                end = bytes.size();
            const QByteArrayView line = QByteArrayView(bytes).sliced(at, end - at).trimmed();
            auto value = [&](QByteArrayView name, QByteArrayView &into) {
                if (!line.startsWith(name))
                    return false;
                into = line.sliced(name.size()).trimmed();
                return true;
            };
            if (first) {
                f.header = line;
                first = false;
            } else if (value("check: ", f.check)) {
                f.checkAt = at;
            } else {
                value("format: ", f.format) || value("public: ", f.pub)
                    || value("fingerprint: ", f.fingerprint) || value("kdf: ", f.kdf)
                    || value("opslimit: ", f.ops) || value("memlimit: ", f.mem)
                    || value("salt: ", f.salt) || value("nonce: ", f.nonce)
                    || value("ciphertext: ", f.cipher) || value("secret: ", f.secret);
            }
            at = end + 1;
        }
        return f;
    }

    /// Hex of exactly `n` bytes into `out`.
    bool unhex(QByteArrayView hex, unsigned char *out, size_t n)
    {
        size_t got = 0;
        const char *end = nullptr;
        return hex.size() == qsizetype(2 * n)
            && sodium_hex2bin(out, n, hex.data(), size_t(hex.size()), nullptr, &got, &end) == 0
            && got == n;
    }

    QByteArray unhexPlain(QByteArrayView hex, size_t n)
    {
        QByteArray out(qsizetype(n), '\0');
        if (!unhex(hex, reinterpret_cast<unsigned char *>(out.data()), n))
            return {};
        return out;
    }

    QByteArray checkOf(QByteArrayView bytes)
    {
        QByteArray h(32, '\0');
        crypto_generichash(reinterpret_cast<unsigned char *>(h.data()), size_t(h.size()),
                           reinterpret_cast<const unsigned char *>(bytes.data()),
                           quint64(bytes.size()), nullptr, 0);
        return h;
    }

    /// The limits a file may ask for: libsodium's least up to its "sensitive" ones (a hostile
    /// file cannot make a load take all memory).
    bool sane(const KeyDerivationLimits &l)
    {
        return l.opslimit >= crypto_pwhash_OPSLIMIT_MIN
            && l.opslimit <= 4 * quint64(crypto_pwhash_OPSLIMIT_SENSITIVE)
            && l.memlimit >= crypto_pwhash_MEMLIMIT_MIN
            && l.memlimit <= quint64(crypto_pwhash_MEMLIMIT_SENSITIVE);
    }

    /// The secretbox key of `passphrase`; null when out of memory.
    std::unique_ptr<Secret> derive(const QByteArray &passphrase, const unsigned char *salt,
                                   const KeyDerivationLimits &l)
    {
        auto key = std::make_unique<Secret>(kKeyBytes);
        if (crypto_pwhash(key->data, kKeyBytes, passphrase.constData(),
                          quint64(passphrase.size()), salt, l.opslimit, size_t(l.memlimit),
                          crypto_pwhash_ALG_ARGON2ID13)
            != 0)
            return nullptr;
        return key;
    }

    std::optional<ArchiveError> writeFile(const QString &path, const QByteArray &text,
                                          bool replace)
    {
        const QString shown = QDir::toNativeSeparators(path);
        if (!replace && QFileInfo::exists(path))
            return err(ArchiveErrorCode::Conflict, MessageCode::StationKeyExists, { shown });
        QSaveFile f(path);
        if (!f.open(QIODevice::WriteOnly))
            return err(ArchiveErrorCode::Io, MessageCode::ArchiveFileNotWritten,
                       { shown, f.errorString() });
        // Owner-only before a byte of the key is written.
        f.setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner);
        f.write(text);
        if (!f.commit())
            return err(ArchiveErrorCode::Io, MessageCode::ArchiveFileNotWritten,
                       { shown, f.errorString() });
        QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
        return std::nullopt;
    }

    int characters(const QByteArray &utf8)
    {
        return int(QString::fromUtf8(utf8).toUcs4().size());
    }
} // namespace

KeyDerivationLimits KeyDerivationLimits::moderate()
{
    return { crypto_pwhash_OPSLIMIT_MODERATE, crypto_pwhash_MEMLIMIT_MODERATE };
}

KeyDerivationLimits KeyDerivationLimits::leastForTests()
{
    return { crypto_pwhash_OPSLIMIT_MIN, crypto_pwhash_MEMLIMIT_MIN };
}

ArchiveResult<StationKey> StationKey::generate()
{
    if (!ready())
        return err(ArchiveErrorCode::Io, MessageCode::StationKeyNoSodium);
    StationKey k;
    k.m_public.resize(crypto_sign_PUBLICKEYBYTES);
    auto secret = std::make_shared<Secret>(crypto_sign_SECRETKEYBYTES);
    crypto_sign_keypair(reinterpret_cast<unsigned char *>(k.m_public.data()), secret->data);
    k.m_secret = std::move(secret);
    return k;
}

std::optional<ArchiveError> StationKey::checkNewPassphrase(const QByteArray &first,
                                                           const QByteArray &second)
{
    if (first != second)
        return err(ArchiveErrorCode::InvalidInput, MessageCode::StationKeyPassphraseMismatch);
    if (characters(first) < kMinPassphraseChars)
        return err(ArchiveErrorCode::InvalidInput, MessageCode::StationKeyPassphraseTooShort,
                   { QString::number(kMinPassphraseChars) });
    return std::nullopt;
}

std::optional<ArchiveError> StationKey::write(const QString &path, const QByteArray &passphrase,
                                              const KeyDerivationLimits &limits,
                                              bool replace) const
{
    if (!ready())
        return err(ArchiveErrorCode::Io, MessageCode::StationKeyNoSodium);
    if (characters(passphrase) < kMinPassphraseChars)
        return err(ArchiveErrorCode::InvalidInput, MessageCode::StationKeyPassphraseTooShort,
                   { QString::number(kMinPassphraseChars) });
    if (!m_secret || !sane(limits))
        return err(ArchiveErrorCode::InvalidInput, MessageCode::StationKeyDamaged,
                   { QDir::toNativeSeparators(path) });
    unsigned char salt[crypto_pwhash_SALTBYTES];
    unsigned char nonce[crypto_secretbox_NONCEBYTES];
    randombytes_buf(salt, sizeof salt);
    randombytes_buf(nonce, sizeof nonce);
    const std::unique_ptr<Secret> key = derive(passphrase, salt, limits);
    if (!key)
        return err(ArchiveErrorCode::Io, MessageCode::StationKeyNoSodium);
    QByteArray cipher(qsizetype(kCipherBytes), '\0');
    crypto_secretbox_easy(reinterpret_cast<unsigned char *>(cipher.data()), m_secret->data,
                          m_secret->size, nonce, key->data);
    QByteArray text = kHeader + "\nformat: 2\npublic: " + m_public.toHex()
        + "\nfingerprint: " + fingerprint().toLatin1() + "\nkdf: argon2id13\nopslimit: "
        + QByteArray::number(limits.opslimit) + "\nmemlimit: "
        + QByteArray::number(limits.memlimit) + "\nsalt: "
        + QByteArray(reinterpret_cast<const char *>(salt), sizeof salt).toHex() + "\nnonce: "
        + QByteArray(reinterpret_cast<const char *>(nonce), sizeof nonce).toHex()
        + "\nciphertext: " + cipher.toHex() + '\n';
    text += "check: " + checkOf(text).toHex() + '\n';
    return writeFile(path, text, replace);
}

std::optional<ArchiveError> StationKey::writePublic(const QString &path) const
{
    QSaveFile pub(path + QStringLiteral(".pub"));
    if (!pub.open(QIODevice::WriteOnly))
        return err(ArchiveErrorCode::Io, MessageCode::StationKeyPubNotWritten,
                   { QDir::toNativeSeparators(path) });
    pub.write(kHeader + " public key\npublic: " + m_public.toHex() + "\nfingerprint: "
              + fingerprint().toLatin1() + '\n');
    if (!pub.commit())
        return err(ArchiveErrorCode::Io, MessageCode::StationKeyPubNotWritten,
                   { QDir::toNativeSeparators(path) });
    return std::nullopt;
}

std::optional<ArchiveError> StationKey::save(const QString &path, const QByteArray &passphrase,
                                             const KeyDerivationLimits &limits) const
{
    if (QFileInfo::exists(path))
        return err(ArchiveErrorCode::Conflict, MessageCode::StationKeyExists,
                   { QDir::toNativeSeparators(path) });
    if (auto e = write(path, passphrase, limits, false))
        return e;
    return writePublic(path);
}

std::optional<ArchiveError> StationKey::saveUnprotected(const QString &path) const
{
    if (!m_secret)
        return err(ArchiveErrorCode::InvalidInput, MessageCode::StationKeyDamaged,
                   { QDir::toNativeSeparators(path) });
    WipedBytes text;
    text.bytes.reserve(512);
    text.bytes = kHeader + "\npublic: " + m_public.toHex() + "\nsecret: ";
    const qsizetype at = text.bytes.size();
    text.bytes.resize(at + qsizetype(2 * m_secret->size) + 1);
    sodium_bin2hex(text.bytes.data() + at, 2 * m_secret->size + 1, m_secret->data, m_secret->size);
    text.bytes[text.bytes.size() - 1] = '\n';
    if (auto e = writeFile(path, text.bytes, false))
        return e;
    return writePublic(path);
}

namespace {
    /// The bytes of a key file, after the checks of its owner and rights.
    ArchiveResult<QByteArray> readChecked(const QString &path)
    {
        if (!ready())
            return err(ArchiveErrorCode::Io, MessageCode::StationKeyNoSodium);
        const QString shown = QDir::toNativeSeparators(path);
        const QFileInfo fi(path);
        if (!fi.exists())
            return err(ArchiveErrorCode::NotFound, MessageCode::StationKeyNone, { shown });
        if (fi.ownerId() != ::geteuid())
            return err(ArchiveErrorCode::PermissionDenied, MessageCode::StationKeyOtherOwner,
                       { shown });
        const QFileDevice::Permissions others = QFileDevice::ReadGroup | QFileDevice::WriteGroup
            | QFileDevice::ExeGroup | QFileDevice::ReadOther | QFileDevice::WriteOther
            | QFileDevice::ExeOther;
        if (fi.permissions() & others)
            return err(ArchiveErrorCode::PermissionDenied, MessageCode::StationKeyOthersAccess,
                       { shown });
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly))
            return err(ArchiveErrorCode::Io, MessageCode::ArchiveFileNotRead,
                       { shown, f.errorString() });
        return f.read(4096);
    }

    /// The file's fields checked as far as they go without the passphrase: the public key, and
    /// for format 2 the limits, salt, nonce, ciphertext and the check of the bytes.
    struct Checked {
        QByteArray publicKey;
        bool isProtected = false;
        KeyDerivationLimits limits;
        QByteArray salt, nonce, cipher;
    };

    ArchiveResult<Checked> check(const QString &path, const QByteArray &bytes, const Fields &f)
    {
        const QString shown = QDir::toNativeSeparators(path);
        Checked c;
        c.publicKey = unhexPlain(f.pub, crypto_sign_PUBLICKEYBYTES);
        if (f.header != kHeader || c.publicKey.isEmpty())
            return err(ArchiveErrorCode::InvalidInput, MessageCode::StationKeyNotAKey, { shown });
        if (f.format.isNull()) {
            if (f.secret.size() != 2 * crypto_sign_SECRETKEYBYTES)
                return err(ArchiveErrorCode::InvalidInput, MessageCode::StationKeyNotAKey,
                           { shown });
            return c;
        }
        if (f.format != "2")
            return err(ArchiveErrorCode::InvalidInput, MessageCode::StationKeyNotAKey, { shown });
        c.isProtected = true;
        auto damaged = [&] {
            return err(ArchiveErrorCode::InvalidInput, MessageCode::StationKeyDamaged, { shown });
        };
        if (f.checkAt < 0 || unhexPlain(f.check, 32) != checkOf(QByteArrayView(bytes).first(f.checkAt)))
            return damaged();
        bool opsOk = false, memOk = false;
        c.limits.opslimit = f.ops.toByteArray().toULongLong(&opsOk);
        c.limits.memlimit = f.mem.toByteArray().toULongLong(&memOk);
        c.salt = unhexPlain(f.salt, crypto_pwhash_SALTBYTES);
        c.nonce = unhexPlain(f.nonce, crypto_secretbox_NONCEBYTES);
        c.cipher = unhexPlain(f.cipher, kCipherBytes);
        if (f.kdf != "argon2id13" || !opsOk || !memOk || !sane(c.limits) || c.salt.isEmpty()
            || c.nonce.isEmpty() || c.cipher.isEmpty()
            || (!f.fingerprint.isNull()
                && f.fingerprint != StationKey::fingerprintOf(c.publicKey).toLatin1()))
            return damaged();
        return c;
    }
} // namespace

ArchiveResult<StationKeyFileInfo> StationKey::inspect(const QString &path)
{
    auto bytes = readChecked(path);
    if (!bytes)
        return bytes.error();
    WipedBytes wiped { std::move(*bytes) };
    auto c = check(path, wiped.bytes, parse(wiped.bytes));
    if (!c)
        return c.error();
    return StationKeyFileInfo { c->publicKey, fingerprintOf(c->publicKey), c->isProtected,
                                c->limits };
}

bool StationKey::isProtected(const QString &path)
{
    auto i = inspect(path);
    return i && i->isProtected;
}

ArchiveResult<StationKey> StationKey::load(const QString &path,
                                           const std::optional<QByteArray> &passphrase)
{
    auto read = readChecked(path);
    if (!read)
        return read.error();
    WipedBytes wiped { std::move(*read) };
    const QString shown = QDir::toNativeSeparators(path);
    const Fields f = parse(wiped.bytes);
    auto c = check(path, wiped.bytes, f);
    if (!c)
        return c.error();
    StationKey k;
    k.m_public = c->publicKey;
    k.m_protected = c->isProtected;
    auto secret = std::make_shared<Secret>(crypto_sign_SECRETKEYBYTES);
    if (!c->isProtected) {
        if (!unhex(f.secret, secret->data, secret->size))
            return err(ArchiveErrorCode::InvalidInput, MessageCode::StationKeyNotAKey, { shown });
    } else {
        if (!passphrase)
            return err(ArchiveErrorCode::PasswordNeeded, MessageCode::StationKeyPassphraseNeeded,
                       { shown });
        const auto *salt = reinterpret_cast<const unsigned char *>(c->salt.constData());
        const std::unique_ptr<Secret> key = derive(*passphrase, salt, c->limits);
        if (!key)
            return err(ArchiveErrorCode::Io, MessageCode::StationKeyNoSodium);
        // The tag refuses a wrong passphrase; a file damaged on disk failed the check above.
        if (crypto_secretbox_open_easy(
                secret->data, reinterpret_cast<const unsigned char *>(c->cipher.constData()),
                quint64(c->cipher.size()),
                reinterpret_cast<const unsigned char *>(c->nonce.constData()), key->data)
            != 0)
            return err(ArchiveErrorCode::PermissionDenied, MessageCode::StationKeyWrongPassphrase,
                       { shown });
    }
    // The public key is the second half of the secret one.
    if (sodium_memcmp(secret->data + crypto_sign_SEEDBYTES, k.m_public.constData(),
                      crypto_sign_PUBLICKEYBYTES)
        != 0)
        return err(ArchiveErrorCode::InvalidInput, MessageCode::StationKeyDamaged, { shown });
    k.m_secret = std::move(secret);
    return k;
}

std::optional<ArchiveError> StationKey::protect(const QString &path, const QByteArray &passphrase,
                                                const KeyDerivationLimits &limits)
{
    auto info = inspect(path);
    if (!info)
        return info.error();
    if (info->isProtected)
        return err(ArchiveErrorCode::Conflict, MessageCode::StationKeyAlreadyProtected,
                   { QDir::toNativeSeparators(path) });
    auto k = load(path);
    if (!k)
        return k.error();
    return k->write(path, passphrase, limits, true);
}

std::optional<ArchiveError> StationKey::changePassphrase(const QString &path,
                                                         const QByteArray &old,
                                                         const QByteArray &newPassphrase,
                                                         const KeyDerivationLimits &limits)
{
    if (characters(newPassphrase) < kMinPassphraseChars)
        return err(ArchiveErrorCode::InvalidInput, MessageCode::StationKeyPassphraseTooShort,
                   { QString::number(kMinPassphraseChars) });
    auto k = load(path, old);
    if (!k)
        return k.error();
    return k->write(path, newPassphrase, limits, true);
}

QByteArray StationKey::sign(QByteArrayView message) const
{
    QByteArray sig(crypto_sign_BYTES, '\0');
    if (!m_secret)
        return sig;
    crypto_sign_detached(reinterpret_cast<unsigned char *>(sig.data()), nullptr,
                         reinterpret_cast<const unsigned char *>(message.data()),
                         static_cast<unsigned long long>(message.size()), m_secret->data);
    return sig;
}

QString StationKey::fingerprintOf(const QByteArray &publicKey)
{
    return core::publicKeyFingerprint(publicKey);
}

bool StationKey::verify(const QByteArray &publicKey, QByteArrayView message, const QByteArray &signature)
{
    if (!ready() || publicKey.size() != crypto_sign_PUBLICKEYBYTES || signature.size() != crypto_sign_BYTES)
        return false;
    return crypto_sign_verify_detached(reinterpret_cast<const unsigned char *>(signature.constData()),
                                       reinterpret_cast<const unsigned char *>(message.data()),
                                       static_cast<unsigned long long>(message.size()),
                                       reinterpret_cast<const unsigned char *>(publicKey.constData()))
        == 0;
}

void sealRecord(core::InspectionRecord &record, const StationKey &key)
{
    record.seal = core::RecordSeal{key.publicKey(), key.sign(record.signedBytes())}; // signedBytes() leaves any old seal out
}

bool sealVerifies(const core::EmbeddedRecord &record)
{
    return record.seal
        && StationKey::verify(record.seal->publicKey, record.signedBytes, record.seal->signature);
}

} // namespace brakelab::archive
