// SPDX-License-Identifier: GPL-3.0-or-later
// The station key at rest (core/archive/station_key.h, docs/archive.md "The station key at
// rest"): format 2 keeps the secret key encrypted under a passphrase (Argon2id, secretbox); the
// earlier, unencrypted format still loads and says so; protect and change the passphrase; the
// file's owner and rights are checked as before. Derivations use libsodium's least limits, but
// one, which checks that the moderate ones are what a file written by default says.
#include "core/archive/station_key.h"

#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QtTest>

#include <sodium.h>

using namespace brakelab;
using namespace brakelab::archive;

namespace {

const KeyDerivationLimits kFast = KeyDerivationLimits::leastForTests();

QByteArray fileBytes(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void writeBytes(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(bytes);
    f.close();
    QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
}

/// The secret key of a format-1 file, in hex (what must never appear in a format-2 one).
QByteArray secretHexOf(const QString &format1Path)
{
    for (const QByteArray &l : fileBytes(format1Path).split('\n'))
        if (l.startsWith("secret: "))
            return l.mid(8).trimmed();
    return {};
}

/// The value of `name: ` in a key file's text.
QByteArray field(const QByteArray &text, const QByteArray &name)
{
    for (const QByteArray &l : text.split('\n'))
        if (l.startsWith(name + ": "))
            return l.mid(name.size() + 2).trimmed();
    return {};
}

} // namespace

class TstStationKey : public QObject
{
    Q_OBJECT

    QTemporaryDir m_tmp;

    QString path(const char *name) const { return m_tmp.filePath(QLatin1String(name)); }

private slots:
    void aProtectedKeySignsWithTheRightPassphraseOnly()
    {
        auto k = StationKey::generate();
        QVERIFY(k);
        const QString p = path("station.key");
        const QByteArray phrase = "Brems weg 44415";
        QVERIFY(!k->save(p, phrase, kFast));
        QCOMPARE(QFileInfo(p).permissions() & ~(QFileDevice::ReadOwner | QFileDevice::WriteOwner
                                                | QFileDevice::ReadUser | QFileDevice::WriteUser),
                 QFileDevice::Permissions());
        QVERIFY(StationKey::isProtected(p));
        // The public part stays readable without the passphrase.
        auto info = StationKey::inspect(p);
        QVERIFY(info);
        QVERIFY(info->isProtected);
        QCOMPARE(info->publicKey, k->publicKey());
        QCOMPARE(info->fingerprint, k->fingerprint());
        QCOMPARE(info->limits, kFast);
        const QByteArray text = fileBytes(p);
        QVERIFY(text.startsWith("BrakeLab station key (Ed25519)\nformat: 2\npublic: "
                                + k->publicKey().toHex() + '\n'));
        QCOMPARE(field(text, "fingerprint"), k->fingerprint().toLatin1());
        QCOMPARE(field(text, "kdf"), QByteArray("argon2id13"));
        QCOMPARE(field(text, "salt").size(), 32);
        QCOMPARE(field(text, "nonce").size(), 48);
        QCOMPARE(field(text, "ciphertext").size(), 2 * (64 + 16));
        QVERIFY(field(text, "secret").isEmpty());
        // Right passphrase: signs, and the signature verifies with the public key.
        auto loaded = StationKey::load(p, phrase);
        QVERIFY2(loaded, loaded ? "" : qPrintable(loaded.error().detail));
        QVERIFY(loaded->isProtected());
        QCOMPARE(loaded->fingerprint(), k->fingerprint());
        const QByteArray sig = loaded->sign("GB/T 44415-2024 record");
        QCOMPARE(sig, k->sign("GB/T 44415-2024 record")); // Ed25519 is deterministic
        QVERIFY(StationKey::verify(k->publicKey(), "GB/T 44415-2024 record", sig));
        // No passphrase, a wrong one (one character off): refused with their own codes.
        auto none = StationKey::load(p);
        QVERIFY(!none);
        QCOMPARE(none.error().message, core::MessageCode::StationKeyPassphraseNeeded);
        QCOMPARE(none.error().code, ArchiveErrorCode::PasswordNeeded);
        auto wrong = StationKey::load(p, QByteArray("Brems weg 44416"));
        QVERIFY(!wrong);
        QCOMPARE(wrong.error().message, core::MessageCode::StationKeyWrongPassphrase);
        QVERIFY(wrong.error().detail.contains(p));
    }

    void theFileHoldsNoSecret()
    {
        // The same key in both formats: the format-2 file contains neither the secret key's hex
        // nor its seed (its first 32 bytes), in either case.
        auto k = StationKey::generate();
        QVERIFY(k);
        const QString old = path("plain.key");
        const QString prot = path("protected.key");
        QVERIFY(!k->saveUnprotected(old));
        QVERIFY(!k->save(prot, "a passphrase here", kFast));
        const QByteArray secret = secretHexOf(old);
        QCOMPARE(secret.size(), 128);
        QCOMPARE(secret.right(64), k->publicKey().toHex()); // the second half is the public key
        const QByteArray text = fileBytes(prot).toLower();
        QVERIFY(!text.contains(secret));
        QVERIFY(!text.contains(secret.left(64)));
        QVERIFY(!text.contains(secret.left(16)));
        QVERIFY(!fileBytes(prot).contains(QByteArray::fromHex(secret.left(64))));
    }

    void aTamperedFileIsDamagedNotAWrongPassphrase()
    {
        auto k = StationKey::generate();
        QVERIFY(k);
        const QString p = path("tamper.key");
        const QByteArray phrase = "tamper proof 1";
        QVERIFY(!k->save(p, phrase, kFast));
        const QByteArray good = fileBytes(p);
        // One hex digit of the ciphertext changed.
        const QByteArray cipher = field(good, "ciphertext");
        QByteArray flipped = cipher;
        flipped[10] = flipped[10] == '0' ? '1' : '0';
        writeBytes(p, QByteArray(good).replace(cipher, flipped));
        auto a = StationKey::load(p, phrase);
        QVERIFY(!a);
        QCOMPARE(a.error().message, core::MessageCode::StationKeyDamaged);
        // The check line computed again by whoever changed it (it is no secret): the
        // secretbox's tag still refuses the ciphertext; no key comes out.
        {
            QByteArray text = QByteArray(good).replace(cipher, flipped);
            text.truncate(text.indexOf("check: "));
            QByteArray h(32, '\0');
            crypto_generichash(reinterpret_cast<unsigned char *>(h.data()), 32,
                               reinterpret_cast<const unsigned char *>(text.constData()),
                               quint64(text.size()), nullptr, 0);
            writeBytes(p, text + "check: " + h.toHex() + '\n');
            auto b = StationKey::load(p, phrase);
            QVERIFY(!b);
            QCOMPARE(b.error().message, core::MessageCode::StationKeyWrongPassphrase);
            // Without its check line a file is damaged.
            writeBytes(p, text);
            auto n = StationKey::load(p, phrase);
            QVERIFY(!n);
            QCOMPARE(n.error().message, core::MessageCode::StationKeyDamaged);
        }
        // The public key swapped for another key's (and the fingerprint with it).
        auto other = StationKey::generate();
        QVERIFY(other);
        writeBytes(p, QByteArray(good).replace(k->publicKey().toHex(),
                                                other->publicKey().toHex()));
        auto c = StationKey::load(p, phrase);
        QVERIFY(!c);
        QCOMPARE(c.error().message, core::MessageCode::StationKeyDamaged);
        // Limits beyond what any key uses (1 TiB): refused before any derivation.
        writeBytes(p, QByteArray(good).replace("memlimit: " + field(good, "memlimit"),
                                                "memlimit: 1099511627776"));
        auto d = StationKey::load(p, phrase);
        QVERIFY(!d);
        QCOMPARE(d.error().message, core::MessageCode::StationKeyDamaged);
        // The good bytes back: loads.
        writeBytes(p, good);
        QVERIFY(StationKey::load(p, phrase));
    }

    void theEarlierFormatLoadsAndSaysItIsUnprotected()
    {
        auto k = StationKey::generate();
        QVERIFY(k);
        const QString p = path("format1.key");
        QVERIFY(!k->saveUnprotected(p));
        const QByteArray text = fileBytes(p);
        QVERIFY(text.startsWith("BrakeLab station key (Ed25519)\npublic: "));
        QVERIFY(!text.contains("format:"));
        QVERIFY(!StationKey::isProtected(p));
        auto loaded = StationKey::load(p); // no passphrase needed
        QVERIFY2(loaded, loaded ? "" : qPrintable(loaded.error().detail));
        QVERIFY(!loaded->isProtected());
        QCOMPARE(loaded->sign("x"), k->sign("x"));
        // A passphrase given to it is not needed and does not matter.
        QVERIFY(StationKey::load(p, QByteArray("whatever it is")));
        // Its halves that do not match: damaged, as before.
        const QByteArray secret = secretHexOf(p);
        QByteArray bad = secret;
        bad[127] = bad[127] == 'a' ? 'b' : 'a';
        writeBytes(p, QByteArray(text).replace(secret, bad));
        auto d = StationKey::load(p);
        QVERIFY(!d);
        QCOMPARE(d.error().message, core::MessageCode::StationKeyDamaged);
    }

    void protectAndChangeThePassphrase()
    {
        auto k = StationKey::generate();
        QVERIFY(k);
        const QString p = path("migrate.key");
        QVERIFY(!k->saveUnprotected(p));
        const QByteArray pub = fileBytes(p + QStringLiteral(".pub"));
        // Too short (7 characters, 21 bytes in UTF-8: characters count), then protected.
        auto shortOne = StationKey::protect(p, QByteArray("制动距离测试七"), kFast);
        QVERIFY(shortOne);
        QCOMPARE(shortOne->message, core::MessageCode::StationKeyPassphraseTooShort);
        QCOMPARE(shortOne->args, QStringList { QStringLiteral("8") });
        QVERIFY(!StationKey::isProtected(p));
        QVERIFY(!StationKey::protect(p, QByteArray("制动距离测试八个"), kFast));
        QVERIFY(StationKey::isProtected(p));
        QVERIFY(secretHexOf(p).isEmpty());
        QCOMPARE(fileBytes(p + QStringLiteral(".pub")), pub);
        QCOMPARE(QFileInfo(p).permissions() & (QFileDevice::ReadGroup | QFileDevice::ReadOther
                                               | QFileDevice::WriteOther),
                 QFileDevice::Permissions());
        auto again = StationKey::protect(p, QByteArray("another passphrase"), kFast);
        QVERIFY(again);
        QCOMPARE(again->message, core::MessageCode::StationKeyAlreadyProtected);
        auto one = StationKey::load(p, QByteArray("制动距离测试八个"));
        QVERIFY(one);
        QCOMPARE(one->sign("m"), k->sign("m"));
        // Change: the old passphrase must open it; afterwards only the new one does.
        const QByteArray before = fileBytes(p);
        auto refused = StationKey::changePassphrase(p, "not the one", "the new passphrase", kFast);
        QVERIFY(refused);
        QCOMPARE(refused->message, core::MessageCode::StationKeyWrongPassphrase);
        QCOMPARE(fileBytes(p), before);
        QVERIFY(!StationKey::changePassphrase(p, QByteArray("制动距离测试八个"),
                                              "the new passphrase", kFast));
        const QByteArray after = fileBytes(p);
        QVERIFY(field(after, "salt") != field(before, "salt"));
        QVERIFY(field(after, "nonce") != field(before, "nonce"));
        QCOMPARE(field(after, "public"), field(before, "public"));
        auto oldOne = StationKey::load(p, QByteArray("制动距离测试八个"));
        QVERIFY(!oldOne);
        QCOMPARE(oldOne.error().message, core::MessageCode::StationKeyWrongPassphrase);
        auto newOne = StationKey::load(p, QByteArray("the new passphrase"));
        QVERIFY(newOne);
        QCOMPARE(newOne->sign("m"), k->sign("m"));
    }

    void newPassphrasesAreCheckedTwice()
    {
        auto mismatch = StationKey::checkNewPassphrase("eight chars", "eight charz");
        QVERIFY(mismatch);
        QCOMPARE(mismatch->message, core::MessageCode::StationKeyPassphraseMismatch);
        auto tooShort = StationKey::checkNewPassphrase("1234567", "1234567");
        QVERIFY(tooShort);
        QCOMPARE(tooShort->message, core::MessageCode::StationKeyPassphraseTooShort);
        QVERIFY(!StationKey::checkNewPassphrase("12345678", "12345678"));
        auto k = StationKey::generate();
        QVERIFY(k);
        auto e = k->save(path("short.key"), "1234567", kFast);
        QVERIFY(e);
        QCOMPARE(e->message, core::MessageCode::StationKeyPassphraseTooShort);
        QVERIFY(!QFileInfo::exists(path("short.key")));
    }

    void permissionsAreStillChecked()
    {
        auto k = StationKey::generate();
        QVERIFY(k);
        const QString p = path("perm.key");
        QVERIFY(!k->save(p, "permission test", kFast));
        QVERIFY(k->save(p, "permission test", kFast)); // never overwritten
        QFile::setPermissions(p, QFileDevice::ReadOwner | QFileDevice::WriteOwner
                                     | QFileDevice::ReadOther);
        for (auto r : { StationKey::load(p, QByteArray("permission test")),
                        StationKey::load(p) }) {
            QVERIFY(!r);
            QCOMPARE(r.error().message, core::MessageCode::StationKeyOthersAccess);
        }
        auto i = StationKey::inspect(p);
        QVERIFY(!i);
        QCOMPARE(i.error().message, core::MessageCode::StationKeyOthersAccess);
        QVERIFY(StationKey::protect(p, "permission test 2", kFast));
        QFile::setPermissions(p, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
        QVERIFY(StationKey::load(p, QByteArray("permission test")));
    }

    void keygenLimitsAreModerateAndTheFileSaysThem()
    {
        // One derivation at libsodium's moderate limits (about a second, 256 MiB): what save()
        // writes by default, and what load() reads back from the file.
        auto k = StationKey::generate();
        QVERIFY(k);
        const QString p = path("moderate.key");
        QVERIFY(!k->save(p, "moderate limits"));
        const QByteArray text = fileBytes(p);
        QCOMPARE(field(text, "opslimit"), QByteArray("3"));
        QCOMPARE(field(text, "memlimit"), QByteArray::number(256 * 1024 * 1024));
        auto info = StationKey::inspect(p);
        QVERIFY(info);
        QCOMPARE(info->limits, KeyDerivationLimits::moderate());
        QElapsedTimer t;
        t.start();
        auto loaded = StationKey::load(p, QByteArray("moderate limits"));
        QVERIFY(loaded);
        QCOMPARE(loaded->publicKey(), k->publicKey());
        // The least limits take a fraction of that: the file's limits are used, not a default.
        const qint64 moderateMs = t.elapsed();
        QVERIFY(!k->save(path("least.key"), "least limits", kFast));
        t.restart();
        QVERIFY(StationKey::load(path("least.key"), QByteArray("least limits")));
        QVERIFY2(t.elapsed() * 5 < moderateMs + 5,
                 qPrintable(QStringLiteral("%1 ms vs %2 ms").arg(t.elapsed()).arg(moderateMs)));
    }
};

QTEST_GUILESS_MAIN(TstStationKey)
#include "tst_station_key.moc"
