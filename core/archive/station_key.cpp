// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/archive/station_key.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

#include <sodium.h>
#include <unistd.h>

namespace brakelab::archive {

namespace {
    const QByteArray kHeader = "BrakeLab station key (Ed25519)";

    using core::MessageCode;

    ArchiveError err(ArchiveErrorCode code, MessageCode message, QStringList args = {})
    {
        return ArchiveError::coded(code, message, std::move(args));
    }

    bool ready()
    {
        static const bool ok = sodium_init() >= 0;
        return ok;
    }
} // namespace

ArchiveResult<StationKey> StationKey::generate()
{
    if (!ready())
        return err(ArchiveErrorCode::Io, MessageCode::StationKeyNoSodium);
    StationKey k;
    k.m_public.resize(crypto_sign_PUBLICKEYBYTES);
    k.m_secret.resize(crypto_sign_SECRETKEYBYTES);
    crypto_sign_keypair(reinterpret_cast<unsigned char *>(k.m_public.data()),
                        reinterpret_cast<unsigned char *>(k.m_secret.data()));
    return k;
}

std::optional<ArchiveError> StationKey::save(const QString &path) const
{
    const QString shown = QDir::toNativeSeparators(path);
    if (QFileInfo::exists(path))
        return err(ArchiveErrorCode::Conflict, MessageCode::StationKeyExists, { shown });
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return err(
            ArchiveErrorCode::Io, MessageCode::ArchiveFileNotWritten, { shown, f.errorString() });
    // Owner-only before a byte of the secret is written.
    f.setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    f.write(kHeader + "\npublic: " + m_public.toHex() + "\nsecret: " + m_secret.toHex() + '\n');
    if (!f.commit())
        return err(
            ArchiveErrorCode::Io, MessageCode::ArchiveFileNotWritten, { shown, f.errorString() });
    QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    QSaveFile pub(path + QStringLiteral(".pub"));
    if (!pub.open(QIODevice::WriteOnly))
        return err(ArchiveErrorCode::Io, MessageCode::StationKeyPubNotWritten, { shown });
    pub.write(kHeader + " public key\npublic: " + m_public.toHex() + "\nfingerprint: "
              + fingerprint().toLatin1() + '\n');
    if (!pub.commit())
        return err(ArchiveErrorCode::Io, MessageCode::StationKeyPubNotWritten, { shown });
    return std::nullopt;
}

ArchiveResult<StationKey> StationKey::load(const QString &path)
{
    if (!ready())
        return err(ArchiveErrorCode::Io, MessageCode::StationKeyNoSodium);
    const QString shown = QDir::toNativeSeparators(path);
    const QFileInfo fi(path);
    if (!fi.exists())
        return err(ArchiveErrorCode::NotFound, MessageCode::StationKeyNone, { shown });
    if (fi.ownerId() != ::geteuid())
        return err(
            ArchiveErrorCode::PermissionDenied, MessageCode::StationKeyOtherOwner, { shown });
    const QFileDevice::Permissions others = QFileDevice::ReadGroup | QFileDevice::WriteGroup
        | QFileDevice::ExeGroup | QFileDevice::ReadOther | QFileDevice::WriteOther
        | QFileDevice::ExeOther;
    if (fi.permissions() & others)
        return err(
            ArchiveErrorCode::PermissionDenied, MessageCode::StationKeyOthersAccess, { shown });
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return err(
            ArchiveErrorCode::Io, MessageCode::ArchiveFileNotRead, { shown, f.errorString() });
    const QList<QByteArray> lines = f.read(4096).split('\n');
    StationKey k;
    for (const QByteArray &l : lines) {
        if (l.startsWith("public: "))
            k.m_public = QByteArray::fromHex(l.mid(8).trimmed());
        else if (l.startsWith("secret: "))
            k.m_secret = QByteArray::fromHex(l.mid(8).trimmed());
    }
    if (lines.value(0).trimmed() != kHeader || k.m_public.size() != crypto_sign_PUBLICKEYBYTES
        || k.m_secret.size() != crypto_sign_SECRETKEYBYTES)
        return err(ArchiveErrorCode::InvalidInput, MessageCode::StationKeyNotAKey, { shown });
    // The public key is the second half of the secret one.
    if (k.m_secret.right(crypto_sign_PUBLICKEYBYTES) != k.m_public)
        return err(ArchiveErrorCode::InvalidInput, MessageCode::StationKeyDamaged, { shown });
    return k;
}

QByteArray StationKey::sign(QByteArrayView message) const
{
    QByteArray sig(crypto_sign_BYTES, '\0');
    crypto_sign_detached(reinterpret_cast<unsigned char *>(sig.data()), nullptr,
                         reinterpret_cast<const unsigned char *>(message.data()),
                         static_cast<unsigned long long>(message.size()),
                         reinterpret_cast<const unsigned char *>(m_secret.constData()));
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
