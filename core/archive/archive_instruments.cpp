// SPDX-License-Identifier: GPL-3.0-or-later
// The station's instrument register in the archive (ISO/IEC 17025 6.4.1 and 6.4.13: the
// equipment is identified, its calibration status known and its records kept; 8.4: records are
// kept unchanged; docs/archive.md, "The instrument register"). Every instrument is a chain of
// versions in the table instrument_versions: a version is saved once and never changed, an edit
// or a retirement is the next version, whose hash covers the hash of the version before:
//
//   hash(serial, n) = SHA-256("brakelab-instrument-chain\n" + hash(serial, n-1) + "\n" + serial
//                             + "\n" + n + "\n" + sha256(content))
//   hash(serial, 0) = 64 × "0"
#include "core/archive/archive.h"

#include "core/archive/db.h"
#include "core/archive/sql_dialect.h"

#include <QCryptographicHash>
#include <QDir>
#include <QJsonDocument>
#include <QSet>

#include <map>

namespace brakelab::archive {

namespace {

    const QString kInstrumentFormat = QStringLiteral("brakelab-instrument-version");
    constexpr int kInstrumentFormatVersion = 1;

    ArchiveError plain(ArchiveErrorCode code, const QString &detail)
    {
        ArchiveError e;
        e.code = code;
        e.detail = detail;
        return e;
    }

    QString str(const QJsonObject &o, const char *key)
    {
        return o.value(QLatin1String(key)).toString();
    }

    /// The keys whose values differ between two instrument objects, sorted.
    QStringList changedKeys(const QJsonObject &before, const QJsonObject &after)
    {
        QSet<QString> keys;
        for (auto it = before.begin(); it != before.end(); ++it)
            keys.insert(it.key());
        for (auto it = after.begin(); it != after.end(); ++it)
            keys.insert(it.key());
        QStringList out;
        for (const QString &k : keys)
            if (before.value(k) != after.value(k))
                out << k;
        out.sort();
        return out;
    }

} // namespace

QByteArray Archive::instrumentHash(const QByteArray &previousHash, const QString &serial,
                                   int version, const QByteArray &contentSha256)
{
    const QByteArray text = "brakelab-instrument-chain\n" + previousHash + '\n' + serial.toUtf8()
        + '\n' + QByteArray::number(version) + '\n' + contentSha256;
    return sha256Hex(text);
}

ArchiveResult<InstrumentVersion> Archive::instrumentVersionOf(const Row &r)
{
    InstrumentVersion v;
    v.id = r.at(0).toLongLong();
    v.serial = r.at(1).toString();
    v.version = r.at(2).toInt();
    v.created = parseUtc(r.at(3).toString());
    v.login = r.at(4).toString();
    v.content = r.at(5).toString().toUtf8();
    v.sha256Hex = r.at(6).toString().toLatin1();
    v.hash = r.at(7).toString().toLatin1();
    const QString savedBy = r.value(10).toString();
    if (!savedBy.isEmpty())
        v.login = savedBy; // the server's own record of the login
    QJsonParseError pe;
    const QJsonObject c = QJsonDocument::fromJson(v.content, &pe).object();
    if (pe.error != QJsonParseError::NoError)
        return plain(ArchiveErrorCode::Corrupt,
                     QStringLiteral("instrument %1 version %2: its content is not JSON (%3)")
                         .arg(v.serial)
                         .arg(v.version)
                         .arg(pe.errorString()));
    v.instrumentJson = c.value(QLatin1String("instrument")).toObject();
    core::Result<core::Instrument> i = core::Instrument::fromJson(
        v.instrumentJson, QStringLiteral("instrument %1 version %2").arg(v.serial).arg(v.version));
    if (!i)
        return plain(ArchiveErrorCode::Corrupt, i.error().toString());
    v.instrument = std::move(*i);
    const QString key = r.at(8).toString();
    if (!key.isEmpty()) {
        Signature sg;
        sg.publicKey = QByteArray::fromHex(key.toLatin1());
        sg.fingerprint = StationKey::fingerprintOf(sg.publicKey);
        sg.signedUtc = r.at(3).toString();
        sg.valid = StationKey::verify(sg.publicKey, v.content,
                                      QByteArray::fromHex(r.at(9).toString().toLatin1()));
        v.signature = sg;
    }
    return v;
}

ArchiveResult<std::optional<InstrumentVersion>> Archive::appendInstrument(const QJsonObject &json)
{
    const QString serial = str(json, "serial");
    if (serial.isEmpty())
        return plain(ArchiveErrorCode::InvalidInput,
                     QStringLiteral("an instrument without a serial number cannot be registered"));
    ArchiveResult<std::vector<Row>> latest = m_db->rows(Stmt::InstrumentLatest, { serial });
    if (!latest)
        return latest.error();
    int version = 1;
    QByteArray prev = genesisHash();
    if (!latest->empty()) {
        const Row &l = latest->front();
        const QJsonObject c = QJsonDocument::fromJson(l.at(2).toString().toUtf8()).object();
        const QJsonObject saved = c.value(QLatin1String("instrument")).toObject();
        // Unchanged: no version. Compared as saved and as read back (a register exported by
        // `instruments list --json` and added again gives the same numbers once converted).
        core::Result<core::Instrument> readBack = core::Instrument::fromJson(saved, QString());
        if (saved == json || (readBack && readBack->toJson() == json))
            return std::optional<InstrumentVersion>();
        version = l.at(1).toInt() + 1;
        prev = l.at(3).toString().toLatin1();
    }
    ArchiveResult<QVariant> next = m_db->value(Stmt::NextInstrumentId, {}, 1);
    if (!next)
        return next.error();
    const QString created = nowUtc();
    QJsonObject c;
    c[QLatin1String("format")] = kInstrumentFormat;
    c[QLatin1String("format_version")] = kInstrumentFormatVersion;
    c[QLatin1String("serial")] = serial;
    c[QLatin1String("version")] = version;
    c[QLatin1String("prev_hash")] = QString::fromLatin1(prev);
    c[QLatin1String("created_utc")] = created;
    c[QLatin1String("login")] = m_login;
    c[QLatin1String("software")] = QStringLiteral("BrakeLab " BRAKELAB_VERSION);
    c[QLatin1String("instrument")] = json;
    // Canonical: compact, keys sorted; kept and hashed as these bytes.
    const QByteArray content = QJsonDocument(c).toJson(QJsonDocument::Compact);
    const QByteArray sha = sha256Hex(content);
    const QByteArray hash = instrumentHash(prev, serial, version, sha);
    QString publicKey, signature;
    if (m_key) {
        publicKey = QString::fromLatin1(m_key->publicKey().toHex());
        signature = QString::fromLatin1(m_key->sign(content).toHex());
    }
    const qint64 id = next->toLongLong();
    if (auto e = m_db->exec(Stmt::InsertInstrumentVersion,
                            { id, serial, version, str(json, "role"), str(json, "retired"),
                              created, m_login, QString::fromUtf8(content),
                              QString::fromLatin1(sha), QString::fromLatin1(prev),
                              QString::fromLatin1(hash), publicKey, signature }))
        return *e;
    Row row { id, serial, version, created, m_login, QString::fromUtf8(content),
              QString::fromLatin1(sha), QString::fromLatin1(hash), publicKey, signature,
              QString() };
    ArchiveResult<InstrumentVersion> v = instrumentVersionOf(row);
    if (!v)
        return v.error();
    return std::optional<InstrumentVersion>(std::move(*v));
}

ArchiveResult<std::vector<InstrumentVersion>>
Archive::writeInstruments(const std::vector<QJsonObject> &instruments, const QString &action)
{
    Q_UNUSED(action)
    if (auto refused = writeRefusal())
        return *refused;
    std::vector<InstrumentVersion> saved;
    auto e = m_db->write([&]() -> std::optional<ArchiveError> {
        saved.clear();
        for (const QJsonObject &json : instruments) {
            ArchiveResult<std::optional<InstrumentVersion>> v = appendInstrument(json);
            if (!v)
                return v.error();
            if (*v)
                saved.push_back(std::move(**v));
        }
        return std::nullopt;
    });
    if (e)
        return refused(*e, QStringLiteral("change the instrument register"),
                       QStringLiteral("brakelab_supervisor"));
    return saved;
}

ArchiveResult<std::optional<InstrumentVersion>>
Archive::saveInstrument(const core::Instrument &instrument)
{
    ArchiveResult<std::vector<InstrumentVersion>> saved
        = writeInstruments({ instrument.toJson() }, QStringLiteral("add"));
    if (!saved)
        return saved.error();
    if (saved->empty())
        return std::optional<InstrumentVersion>();
    return std::optional<InstrumentVersion>(std::move(saved->front()));
}

ArchiveResult<std::vector<InstrumentVersion>>
Archive::saveInstruments(const core::InstrumentRegister &reg)
{
    std::vector<QJsonObject> list;
    list.reserve(reg.instruments.size());
    for (const core::Instrument &i : reg.instruments)
        list.push_back(i.toJson());
    return writeInstruments(list, QStringLiteral("add"));
}

ArchiveResult<InstrumentVersion> Archive::retireInstrument(const QString &serial, const QDate &date)
{
    if (!date.isValid())
        return plain(ArchiveErrorCode::InvalidInput,
                     QStringLiteral("retiring an instrument needs the date it was retired"));
    if (auto refused = writeRefusal())
        return *refused;
    std::optional<InstrumentVersion> out;
    auto e = m_db->write([&]() -> std::optional<ArchiveError> {
        out.reset();
        ArchiveResult<std::vector<Row>> latest = m_db->rows(Stmt::InstrumentLatest, { serial });
        if (!latest)
            return latest.error();
        if (latest->empty())
            return plain(ArchiveErrorCode::NotFound,
                         QStringLiteral("the instrument register holds no instrument with the "
                                        "serial number %1")
                             .arg(serial));
        QJsonObject json = QJsonDocument::fromJson(latest->front().at(2).toString().toUtf8())
                               .object()
                               .value(QLatin1String("instrument"))
                               .toObject();
        if (json.contains(QLatin1String("retired")))
            return plain(ArchiveErrorCode::Conflict,
                         QStringLiteral("the instrument %1 was retired on %2 already")
                             .arg(serial, str(json, "retired")));
        // The instrument as saved, with the date added (not re-encoded: its numbers stay the
        // bytes they were).
        json[QLatin1String("retired")] = date.toString(Qt::ISODate);
        ArchiveResult<std::optional<InstrumentVersion>> v = appendInstrument(json);
        if (!v)
            return v.error();
        out = std::move(**v);
        return std::nullopt;
    });
    if (e)
        return refused(*e, QStringLiteral("change the instrument register"),
                       QStringLiteral("brakelab_supervisor"));
    return std::move(*out);
}

ArchiveResult<std::vector<InstrumentVersion>> Archive::currentInstruments()
{
    std::vector<InstrumentVersion> out;
    auto e = m_db->read([&]() -> std::optional<ArchiveError> {
        out.clear();
        ArchiveResult<std::vector<Row>> rows = m_db->rows(Stmt::InstrumentRows);
        if (!rows)
            return rows.error();
        std::map<QString, std::size_t> at; // serial -> index in out (first added first)
        for (const Row &r : *rows) {
            const QString serial = r.at(1).toString();
            const auto it = at.find(serial);
            if (it != at.end() && out[it->second].version >= r.at(2).toInt())
                continue;
            ArchiveResult<InstrumentVersion> v = instrumentVersionOf(r);
            if (!v)
                return v.error();
            if (it == at.end()) {
                at.emplace(serial, out.size());
                out.push_back(std::move(*v));
            } else {
                out[it->second] = std::move(*v);
            }
        }
        return std::nullopt;
    });
    if (e)
        return *e;
    return out;
}

ArchiveResult<core::InstrumentRegister> Archive::instrumentRegister()
{
    ArchiveResult<std::vector<InstrumentVersion>> current = currentInstruments();
    if (!current)
        return current.error();
    core::InstrumentRegister reg;
    for (InstrumentVersion &v : *current)
        reg.instruments.push_back(std::move(v.instrument));
    return reg;
}

ArchiveResult<bool> Archive::hasInstrumentRegister()
{
    ArchiveResult<QVariant> n = m_db->value(Stmt::CountInstrumentVersions, {}, 0);
    if (!n)
        return n.error();
    return n->toLongLong() > 0;
}

ArchiveResult<std::vector<InstrumentVersion>> Archive::instrumentHistory(const QString &serial)
{
    std::vector<InstrumentVersion> out;
    auto e = m_db->read([&]() -> std::optional<ArchiveError> {
        out.clear();
        ArchiveResult<std::vector<Row>> rows = m_db->rows(Stmt::InstrumentHistory, { serial });
        if (!rows)
            return rows.error();
        QJsonObject before;
        for (const Row &r : *rows) {
            ArchiveResult<InstrumentVersion> v = instrumentVersionOf(r);
            if (!v)
                return v.error();
            v->changed = changedKeys(before, v->instrumentJson);
            before = v->instrumentJson;
            out.push_back(std::move(*v));
        }
        return std::nullopt;
    });
    if (e)
        return *e;
    return out;
}

// ---- verify ----------------------------------------------------------------------------------

void Archive::verifyInstruments(VerifyReport &report)
{
    report.instrumentVersions = report.instruments = 0;
    auto problem = [&report](const QString &kind, const QString &detail) {
        report.problems.push_back({ kind, detail });
    };
    const QString kRegister = QStringLiteral("register");
    ArchiveResult<std::vector<Row>> rows = m_db->rows(Stmt::InstrumentVerifyRows);
    if (!rows) {
        problem(QStringLiteral("integrity"),
                QStringLiteral("the instrument register could not be read: %1")
                    .arg(rows.error().detail));
        return;
    }
    QString serial;
    bool first = true;
    int expected = 1;
    QByteArray prevHash;
    QSet<qint64> ids;
    for (const Row &r : *rows) {
        const qint64 id = r.at(0).toLongLong();
        const QString s = r.at(1).toString();
        const int version = r.at(2).toInt();
        const QByteArray content = r.at(7).toByteArray();
        const QByteArray sha = r.at(8).toString().toLatin1();
        const QByteArray prev = r.at(9).toString().toLatin1();
        const QByteArray hash = r.at(10).toString().toLatin1();
        ids.insert(id);
        ++report.instrumentVersions;
        if (first || s != serial) {
            first = false;
            serial = s;
            expected = 1;
            prevHash = genesisHash();
            ++report.instruments;
        }
        const QString what = QStringLiteral("instrument %1 version %2").arg(s).arg(version);
        if (version > expected)
            problem(kRegister, version == expected + 1
                        ? QStringLiteral("instrument %1: version %2 is missing (deleted)")
                              .arg(s)
                              .arg(expected)
                        : QStringLiteral("instrument %1: versions %2 to %3 are missing (deleted)")
                              .arg(s)
                              .arg(expected)
                              .arg(version - 1));
        if (prev != prevHash)
            problem(kRegister,
                    QStringLiteral("%1 does not follow the version before it: its link to version "
                                   "%2 does not match (a version was changed, deleted or "
                                   "inserted)")
                        .arg(what)
                        .arg(version - 1));
        if (instrumentHash(prev, s, version, sha) != hash)
            problem(kRegister, what + QStringLiteral(" was changed (its hash does not match)"));
        prevHash = hash;
        expected = version + 1;
        if (sha256Hex(content) != sha) {
            problem(kRegister,
                    what + QStringLiteral(": its content does not match its SHA-256 (edited)"));
            continue;
        }
        // The columns are copies of the content.
        const QJsonObject c = QJsonDocument::fromJson(content).object();
        const QJsonObject inst = c.value(QLatin1String("instrument")).toObject();
        const std::pair<const char *, std::pair<QString, QString>> columns[] = {
            { "serial", { s, str(c, "serial") } },
            { "version",
              { QString::number(version),
                QString::number(qint64(c.value(QLatin1String("version")).toDouble())) } },
            { "role", { r.at(3).toString(), str(inst, "role") } },
            { "retired", { r.at(4).toString(), str(inst, "retired") } },
            { "created_utc", { r.at(5).toString(), str(c, "created_utc") } },
            { "login", { r.at(6).toString(), str(c, "login") } },
            { "prev_hash", { QString::fromLatin1(prev), str(c, "prev_hash") } },
        };
        for (const auto &[column, values] : columns)
            if (values.first != values.second)
                problem(kRegister, QStringLiteral("%1: %2 '%3' in the table differs from '%4' in "
                                                  "its content (edited)")
                                       .arg(what, QLatin1String(column), values.first,
                                            values.second));
        const QString key = r.at(11).toString();
        if (!key.isEmpty()) {
            const QByteArray publicKey = QByteArray::fromHex(key.toLatin1());
            const QString fp = StationKey::fingerprintOf(publicKey);
            const QString when = r.at(5).toString();
            ++report.signatures;
            if (!StationKey::verify(publicKey, content,
                                    QByteArray::fromHex(r.at(12).toString().toLatin1()))) {
                problem(QStringLiteral("signature"),
                        QStringLiteral("%1: its signature by %2 (%3) does not match its content: "
                                       "it was changed after it was signed")
                            .arg(what, fp, when));
            } else {
                VerifyReport::Signer &sg = report.signers[fp];
                ++sg.count;
                if (sg.first.isEmpty() || when < sg.first)
                    sg.first = when;
                if (when > sg.last)
                    sg.last = when;
            }
        }
    }
    // Ids are never issued twice: one below the largest ever issued that is gone was deleted
    // (the newest version of an instrument included).
    ArchiveResult<QVariant> high = m_db->value(Stmt::InstrumentHighWater, {}, 0);
    const qint64 highWater = high ? high->toLongLong() : 0;
    QList<qint64> missing;
    for (qint64 id = 1; id <= highWater; ++id)
        if (!ids.contains(id))
            missing << id;
    for (int k = 0; k < missing.size() && k < 20; ++k)
        problem(kRegister,
                QStringLiteral("the instrument version numbered %1 in the register is missing "
                               "(deleted)")
                    .arg(missing.at(k)));
}

} // namespace brakelab::archive
