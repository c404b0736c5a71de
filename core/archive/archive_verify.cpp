// SPDX-License-Identifier: GPL-3.0-or-later
// Archive::verify (docs/archive.md, "verify"): every finding is one English line naming the test,
// the chain entry or the file.
#include "core/archive/archive.h"

#include "core/archive/db.h"
#include "core/archive/sql_dialect.h"

#include <QCryptographicHash>
#include <QDir>
#include <QJsonDocument>
#include <QSet>

namespace brakelab::archive {

namespace {

    constexpr int kPage = 500;

    QByteArray sha256Hex(QByteArrayView bytes)
    {
        return QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex();
    }

    void problem(VerifyReport &r, const char *kind, const QString &detail)
    {
        r.problems.push_back({ QString::fromLatin1(kind), detail });
    }

    QString str(const QJsonObject &o, const char *key)
    {
        return o.value(QLatin1String(key)).toString();
    }

} // namespace

VerifyReport Archive::verify(const std::function<bool(qint64, qint64)> &progress)
{
    VerifyReport report;
    const Dialect &d = m_db->dialect();

    // 1. The database file itself.
    ArchiveResult<std::vector<Row>> integrity = m_db->rows(Stmt::IntegrityCheck);
    if (!integrity) {
        problem(report, "integrity",
                QStringLiteral("database corruption: %1").arg(integrity.error().detail));
        return report; // nothing below can be trusted
    }
    QStringList findings;
    for (const Row &r : *integrity) {
        const QString t = r.value(0).toString();
        if (t != QLatin1String("ok") && !t.startsWith(QLatin1String("***")))
            findings << t;
    }
    if (!findings.isEmpty() || (integrity->size() == 1 && integrity->front().value(0).toString() != QLatin1String("ok")))
        problem(report, "integrity",
                QStringLiteral("database corruption (SQLite integrity check): %1")
                    .arg(findings.mid(0, 5).join(QStringLiteral("; "))
                         + (findings.size() > 5 ? QStringLiteral("; …") : QString())));
    if (!report.problems.empty())
        return report;

    // 2. The guards that refuse UPDATE and DELETE.
    ArchiveResult<std::vector<Row>> triggers = m_db->rows(Stmt::GuardTriggers);
    if (triggers) {
        QSet<QString> present;
        for (const Row &r : *triggers)
            present.insert(r.value(0).toString());
        for (const QString &t : d.guardTriggers)
            if (!present.contains(t))
                problem(report, "guard",
                        QStringLiteral("the protection %1 was removed from the database (the "
                                       "tables were opened for changes by hand)")
                            .arg(t));
    } else {
        problem(report, "integrity", QStringLiteral("database corruption: %1").arg(triggers.error().detail));
    }

    // 3. The chain and every entry, in one snapshot (another process may be saving).
    auto e = m_db->read([&]() -> std::optional<ArchiveError> {
        verifyChain(report, progress);
        return std::nullopt;
    });
    if (e)
        problem(report, "integrity", QStringLiteral("the database could not be read: %1").arg(e->detail));

    // 4. The store: every file a test refers to, against its SHA-256.
    ArchiveResult<std::vector<Row>> files = m_db->rows(Stmt::DistinctStoreFiles);
    if (!files) {
        problem(report, "integrity", QStringLiteral("the file list could not be read: %1").arg(files.error().detail));
        return report;
    }
    for (const Row &r : *files) {
        const QByteArray sha = r.at(0).toString().toLatin1();
        const qint64 maxSize = r.at(1).toLongLong(), minSize = r.at(2).toLongLong();
        const qint64 version = r.at(3).toLongLong();
        const QString name = r.at(4).toString();
        ++report.files;
        if (maxSize != minSize)
            problem(report, "row", QStringLiteral("file %1 is listed with two sizes (%2 and %3 "
                                                  "bytes)")
                                       .arg(QString::fromLatin1(sha))
                                       .arg(minSize)
                                       .arg(maxSize));
        switch (m_store.check(sha, maxSize)) {
        case ContentStore::State::Ok:
            break;
        case ContentStore::State::Missing:
            problem(report, "store_missing",
                    QStringLiteral("store file %1 (%2 of test %3) is missing")
                        .arg(QDir::toNativeSeparators(m_store.pathOf(sha)), name)
                        .arg(version));
            break;
        case ContentStore::State::Changed:
            problem(report, "store_changed",
                    QStringLiteral("store file %1 (%2 of test %3) was changed: it does not match "
                                   "its SHA-256")
                        .arg(QDir::toNativeSeparators(m_store.pathOf(sha)), name)
                        .arg(version));
            break;
        case ContentStore::State::Unreadable:
            problem(report, "store_missing",
                    QStringLiteral("store file %1 (%2 of test %3) cannot be read")
                        .arg(QDir::toNativeSeparators(m_store.pathOf(sha)), name)
                        .arg(version));
            break;
        }
        if (progress && !progress(report.entries, report.entries))
            break;
    }
    return report;
}

void Archive::verifyChain(VerifyReport &report, const std::function<bool(qint64, qint64)> &progress)
{
    ArchiveResult<QVariant> total = m_db->value(Stmt::ChainHighWater, {}, 0);
    const qint64 highWater = total ? total->toLongLong() : 0;
    qint64 expected = 1;
    qint64 after = 0;
    QByteArray prevHash = genesisHash();
    for (;;) {
        ArchiveResult<std::vector<Row>> page = m_db->rows(Stmt::ChainPage, { after, kPage });
        if (!page) {
            problem(report, "integrity",
                    QStringLiteral("the chain could not be read: %1").arg(page.error().detail));
            return;
        }
        if (page->empty())
            break;
        for (const Row &r : *page) {
            const qint64 seq = r.at(0).toLongLong();
            const QString kind = r.at(1).toString();
            const qint64 ref = r.at(2).toLongLong();
            const QByteArray entrySha = r.at(3).toString().toLatin1();
            const QByteArray prev = r.at(4).toString().toLatin1();
            const QByteArray hash = r.at(5).toString().toLatin1();
            ++report.entries;
            if (seq > expected)
                problem(report, "chain",
                        seq == expected + 1
                            ? QStringLiteral("chain entry %1 is missing (deleted)").arg(expected)
                            : QStringLiteral("chain entries %1 to %2 are missing (deleted)")
                                  .arg(expected)
                                  .arg(seq - 1));
            if (prev != prevHash)
                problem(report, "chain",
                        QStringLiteral("chain entry %1 does not follow the entry before it: "
                                       "entries were deleted, inserted or reordered")
                            .arg(seq));
            if (chainHash(prev, seq, kind, entrySha) != hash)
                problem(report, "chain",
                        QStringLiteral("chain entry %1 was changed (its hash does not match)").arg(seq));
            if (kind == QLatin1String("version"))
                verifyVersion(report, seq, ref, entrySha);
            else if (kind == QLatin1String("void"))
                verifyVoid(report, seq, ref, entrySha);
            else
                problem(report, "chain", QStringLiteral("chain entry %1 has an unknown kind").arg(seq));
            prevHash = hash;
            report.headHash = hash;
            expected = seq + 1;
            after = seq;
        }
        if (progress && !progress(report.entries, highWater))
            return;
    }
    if (highWater >= expected)
        problem(report, "chain",
                highWater == expected
                    ? QStringLiteral("chain entry %1, the newest, is missing (deleted)").arg(expected)
                    : QStringLiteral("chain entries %1 to %2, the newest, are missing (deleted)")
                          .arg(expected)
                          .arg(highWater));
    for (Stmt s : { Stmt::UnchainedVersions, Stmt::UnchainedVoids }) {
        ArchiveResult<std::vector<Row>> rows = m_db->rows(s);
        if (!rows)
            continue;
        for (const Row &r : *rows)
            problem(report, "unchained",
                    QStringLiteral("%1 %2 is in no chain entry (added by hand)")
                        .arg(s == Stmt::UnchainedVersions ? QStringLiteral("test")
                                                          : QStringLiteral("void mark"))
                        .arg(r.at(0).toLongLong()));
    }
}

void Archive::verifyVersion(VerifyReport &report, qint64 seq, qint64 id, const QByteArray &entrySha)
{
    ArchiveResult<std::vector<Row>> rows = m_db->rows(Stmt::VersionRowForVerify, { id });
    if (!rows || rows->empty()) {
        problem(report, "missing_row",
                QStringLiteral("test %1 (chain entry %2) is missing (deleted)").arg(id).arg(seq));
        return;
    }
    ++report.versions;
    const Row &r = rows->front();
    const QByteArray content = r.at(16).toString().toUtf8();
    const QByteArray sha = r.at(17).toString().toLatin1();
    if (sha256Hex(content) != sha) {
        problem(report, "content",
                QStringLiteral("test %1: its content does not match its SHA-256 (edited)").arg(id));
        return; // the columns below would only repeat it
    }
    if (sha != entrySha) {
        problem(report, "content",
                QStringLiteral("test %1 is not the version chain entry %2 holds (replaced or "
                               "reordered)")
                    .arg(id)
                    .arg(seq));
        return;
    }
    const QJsonObject c = QJsonDocument::fromJson(content).object();
    const QJsonObject meta = c.value(QLatin1String("meta")).toObject();
    const QJsonObject summary = c.value(QLatin1String("summary")).toObject();
    // Every column is a copy of the content: a difference is an edit of the row.
    const std::pair<int, QString> expect[] = {
        { 1, str(c, "uuid") },
        { 3, str(c, "test_uuid") },
        { 4, QString::number(c.value(QLatin1String("version")).toInt()) },
        { 6, str(c, "created_utc") },
        { 7, str(summary, "test_date") },
        { 8, str(meta, "plate") },
        { 9, str(meta, "vin") },
        { 10, str(meta, "make_model") },
        { 11, str(meta, "operator") },
        { 12, str(meta, "test_site") },
        { 13, str(meta, "station") },
        { 14, str(summary, "verdict") },
        { 15, QString::number(summary.value(QLatin1String("runs")).toInt()) },
    };
    static const char *names[] = { "id", "uuid", "test_id", "test_uuid", "version", "previous_id",
        "created_utc", "test_date", "plate", "vin", "make_model", "operator", "site", "station",
        "verdict", "runs" };
    for (const auto &[col, want] : expect) {
        const QString have = r.at(col).toString();
        if (have != want)
            problem(report, "row",
                    QStringLiteral("test %1: %2 '%3' in the table differs from '%4' in its "
                                   "content (edited)")
                        .arg(id)
                        .arg(QLatin1String(names[col]), have, want));
    }
    // The link to the version it replaces.
    const int version = r.at(4).toInt();
    const qint64 testId = r.at(2).toLongLong();
    const QJsonValue previous = c.value(QLatin1String("previous"));
    if (version == 1) {
        if (!r.at(5).isNull() || testId != id || !previous.isNull() || str(c, "test_uuid") != str(c, "uuid"))
            problem(report, "row", QStringLiteral("test %1: a first version with a predecessor "
                                                  "(edited)")
                                       .arg(id));
    } else {
        const qint64 prevId = r.at(5).toLongLong();
        ArchiveResult<std::vector<Row>> prow = m_db->rows(Stmt::VersionRowForVerify, { prevId });
        if (!prow || prow->empty()) {
            problem(report, "missing_row",
                    QStringLiteral("test %1 replaces %2, which is missing (deleted)").arg(id).arg(prevId));
        } else {
            const Row &p = prow->front();
            const QJsonObject pref = previous.toObject();
            if (p.at(4).toInt() != version - 1 || p.at(2).toLongLong() != testId
                || p.at(3).toString() != str(c, "test_uuid")
                || p.at(1).toString() != str(pref, "uuid")
                || p.at(17).toString() != str(pref, "sha256"))
                problem(report, "row",
                        QStringLiteral("test %1 (version %2) is not linked to the version it "
                                       "replaces, %3 (edited)")
                            .arg(id)
                            .arg(version)
                            .arg(prevId));
        }
    }
    // The file list against the content.
    ArchiveResult<std::vector<Row>> files = m_db->rows(Stmt::VersionFiles, { id });
    const QJsonArray want = c.value(QLatin1String("files")).toArray();
    bool same = files && qsizetype(files->size()) == want.size();
    if (same) {
        for (qsizetype i = 0; i < want.size(); ++i) {
            const Row &f = (*files)[std::size_t(i)];
            const QJsonObject w = want.at(i).toObject();
            if (f.at(0).toInt() != i || f.at(1).toString() != str(w, "role")
                || f.at(2).toString() != str(w, "name") || f.at(3).toString() != str(w, "sha256")
                || f.at(4).toLongLong() != qint64(w.value(QLatin1String("size_bytes")).toDouble()))
                same = false;
        }
    }
    if (!same)
        problem(report, "row",
                QStringLiteral("test %1: its list of files differs from its content (edited or "
                               "deleted)")
                    .arg(id));
}

void Archive::verifyVoid(VerifyReport &report, qint64 seq, qint64 id, const QByteArray &entrySha)
{
    ArchiveResult<std::vector<Row>> rows = m_db->rows(Stmt::VoidRowForVerify, { id });
    if (!rows || rows->empty()) {
        problem(report, "missing_row",
                QStringLiteral("void mark %1 (chain entry %2) is missing (deleted)").arg(id).arg(seq));
        return;
    }
    ++report.voids;
    const Row &r = rows->front();
    const QByteArray content = r.at(6).toString().toUtf8();
    const QByteArray sha = r.at(7).toString().toLatin1();
    const qint64 versionId = r.at(2).toLongLong();
    if (sha256Hex(content) != sha) {
        problem(report, "content",
                QStringLiteral("the void mark of test %1: its content does not match its SHA-256 "
                               "(edited)")
                    .arg(versionId));
        return;
    }
    if (sha != entrySha) {
        problem(report, "content", QStringLiteral("void mark %1 is not the one chain entry %2 "
                                                  "holds (replaced or reordered)")
                                       .arg(id)
                                       .arg(seq));
        return;
    }
    const QJsonObject c = QJsonDocument::fromJson(content).object();
    if (r.at(1).toString() != str(c, "uuid") || r.at(3).toString() != str(c, "created_utc")
        || r.at(4).toString() != str(c, "operator") || r.at(5).toString() != str(c, "reason"))
        problem(report, "row",
                QStringLiteral("the void mark of test %1 differs from its content (edited)")
                    .arg(versionId));
    ArchiveResult<std::vector<Row>> v = m_db->rows(Stmt::VersionRowForVerify, { versionId });
    if (!v || v->empty())
        problem(report, "missing_row",
                QStringLiteral("test %1, voided by mark %2, is missing (deleted)").arg(versionId).arg(id));
    else if (v->front().at(1).toString() != str(c, "version_uuid")
             || v->front().at(17).toString() != str(c, "version_sha256"))
        problem(report, "row",
                QStringLiteral("void mark %1 names another test than %2 (edited)").arg(id).arg(versionId));
}

} // namespace brakelab::archive
