// SPDX-License-Identifier: GPL-3.0-or-later
// Archive::verify (docs/archive.md, "verify"): every finding is one English line naming the test,
// the chain entry or the file. The chain and the contents are read page by page in one snapshot;
// the comparisons of the index columns with the content run inside the database (the dialect's
// JSON functions), so that 100 000 tests take seconds (docs/benchmarks.md).
#include "core/archive/archive.h"

#include "core/archive/db.h"
#include "core/archive/file_store.h"
#include "core/archive/sql_dialect.h"
#include "core/archive/station_key.h"

#include <QCryptographicHash>
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSet>

#include <algorithm>
#include <future>
#include <memory>

namespace brakelab::archive {

namespace {

    constexpr int kPage = 1000;


    void problem(VerifyReport &r, const char *kind, const QString &detail)
    {
        r.problems.push_back({ QString::fromLatin1(kind), detail });
    }

    QString text(const QVariant &v)
    {
        return v.isNull() ? QStringLiteral("(none)") : v.toString();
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
    if (!findings.isEmpty()) {
        problem(report, "integrity",
                QStringLiteral("database corruption (SQLite integrity check): %1")
                    .arg(findings.mid(0, 5).join(QStringLiteral("; "))
                         + (findings.size() > 5 ? QStringLiteral("; …") : QString())));
        return report;
    }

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
    }

    // The server: no role may have been granted UPDATE, DELETE or TRUNCATE by hand.
    if (!d.text(Stmt::ForbiddenGrants).isEmpty()) {
        ArchiveResult<std::vector<Row>> grants = m_db->rows(Stmt::ForbiddenGrants);
        if (grants)
            for (const Row &r : *grants)
                problem(report, "guard",
                        QStringLiteral("the login or role %1 was given the right to %2 the table "
                                       "%3 (nobody may)")
                            .arg(r.at(0).toString(), r.at(2).toString().toLower(), r.at(1).toString()));
    }

    // 3. The chain, every content against its hash, every row against its content: one snapshot
    //    (another program may be saving meanwhile).
    auto e = m_db->read([&]() -> std::optional<ArchiveError> {
        const std::size_t before = report.problems.size();
        report.entries = report.versions = report.voids = 0;
        report.problems.resize(before);
        if (!verifyChain(report, progress))
            return std::nullopt;
        verifyVersions(report);
        verifyVoids(report);
        verifySignatures(report);
        verifyInstruments(report);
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
        const QString where
            = QStringLiteral("%1 (%2 of test %3)").arg(m_files->shownAs(sha), name).arg(version);
        ++report.files;
        if (maxSize != minSize)
            problem(report, "row", QStringLiteral("%1 is listed with two sizes (%2 and %3 bytes)")
                                       .arg(where)
                                       .arg(minSize)
                                       .arg(maxSize));
        switch (m_files->check(sha, maxSize, r)) {
        case ContentStore::State::Ok:
            break;
        case ContentStore::State::Missing:
            problem(report, "store_missing", where + QStringLiteral(" is missing"));
            break;
        case ContentStore::State::Changed:
            problem(report, "store_changed",
                    where + QStringLiteral(" was changed: it does not match its SHA-256"));
            break;
        case ContentStore::State::Unreadable:
            problem(report, "store_missing", where + QStringLiteral(" cannot be read"));
            break;
        }
        if (progress && !progress(report.entries, report.entries))
            break;
    }
    return report;
}

bool Archive::verifyChain(VerifyReport &report, const std::function<bool(qint64, qint64)> &progress)
{
    ArchiveResult<QVariant> total = m_db->value(Stmt::ChainHighWater, {}, 0);
    const qint64 highWater = total ? total->toLongLong() : 0;
    qint64 expected = 1;
    QByteArray prevHash = genesisHash();
    for (;;) {
        ArchiveResult<std::vector<Row>> page = m_db->rows(Stmt::ChainPage, { expected - 1, kPage });
        if (!page) {
            problem(report, "integrity",
                    QStringLiteral("the chain could not be read: %1").arg(page.error().detail));
            return false;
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
            const QVariant refSha = r.at(6);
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
            const bool isVersion = kind == QLatin1String("version");
            if (!isVersion && kind != QLatin1String("void"))
                problem(report, "chain", QStringLiteral("chain entry %1 has an unknown kind").arg(seq));
            else if (refSha.isNull())
                problem(report, "missing_row",
                        isVersion ? QStringLiteral("test %1 (chain entry %2) is missing (deleted)").arg(ref).arg(seq)
                                  : QStringLiteral("void mark %1 (chain entry %2) is missing (deleted)").arg(ref).arg(seq));
            else if (refSha.toString().toLatin1() != entrySha)
                problem(report, "content",
                        isVersion ? QStringLiteral("test %1 is not the version chain entry %2 holds "
                                                   "(replaced or reordered)")
                                        .arg(ref)
                                        .arg(seq)
                                  : QStringLiteral("void mark %1 is not the one chain entry %2 "
                                                   "holds (replaced or reordered)")
                                        .arg(ref)
                                        .arg(seq));
            prevHash = hash;
            report.headHash = hash;
            expected = seq + 1;
        }
        if (progress && !progress(report.entries, highWater))
            return false;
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
    return true;
}

namespace {

    /// The index columns of a version row, each a copy of its content: a difference is an edit
    /// of the row.
    const char *const kVersionColumns[] = { "uuid", "test_uuid", "version", "created_utc",
        "test_date", "plate", "vin", "make_model", "operator", "site", "station", "verdict",
        "runs" };
    constexpr int kColumnCount = int(sizeof(kVersionColumns) / sizeof(kVersionColumns[0]));

    /// The columns of Stmt::VersionVerifyPage.
    enum VersionColumn {
        Id, Content, Sha, Columns, TestId = Columns + kColumnCount, PreviousId, Parts, PrevRow,
        PrevVersion, PrevTestId, PrevTestUuid, PrevUuid, PrevSha, FileRows, StoredParts
    };

    using VersionPage = std::vector<Row>;
    /// The problems of each row of a page, in its order.
    using PageProblems = std::vector<std::vector<VerifyProblem>>;

    /// The findings of one version row.
    struct VersionCheck {
        explicit VersionCheck(const Row &row)
            : r(row)
            , id(row.at(Id).toLongLong())
        {
        }

        const Row &r;
        qint64 id;
        /// The content's uuid, test_uuid, version, created_utc, meta, summary, files, previous.
        QJsonArray parts;
        std::vector<VerifyProblem> out;

        void add(const char *kind, const QString &detail)
        {
            out.push_back({ QString::fromLatin1(kind), detail });
        }
    };

    QString field(const QJsonObject &o, const char *k)
    {
        return o.value(QLatin1String(k)).toString();
    }

    /// The whole content (the stored one with its compressed parts put back, schema 6) against
    /// its SHA-256 (ISO/IEC 17025 7.11.2). False: the content itself is not to be trusted, and
    /// there is nothing more to compare with it.
    bool checkContentHash(VersionCheck &v)
    {
        const Row &r = v.r;
        if (sha256Hex(Archive::wholeContent(r.at(Content).toByteArray(), r.value(StoredParts)))
            == r.at(Sha).toString().toLatin1())
            return true;
        v.add("content",
              QStringLiteral("test %1: its content does not match its SHA-256 (edited)").arg(v.id));
        return false;
    }

    /// Every index column against the value in the content.
    void checkColumns(VersionCheck &v)
    {
        const QJsonArray &parts = v.parts;
        const QJsonObject meta = parts.at(4).toObject(), summary = parts.at(5).toObject();
        const QString want[kColumnCount] = {
            parts.at(0).toString(), parts.at(1).toString(),
            QString::number(qint64(parts.at(2).toDouble())), parts.at(3).toString(),
            field(summary, "test_date"), field(meta, "plate"), field(meta, "vin"),
            field(meta, "make_model"), field(meta, "operator"), field(meta, "test_site"),
            field(meta, "station"), field(summary, "verdict"),
            QString::number(qint64(summary.value(QLatin1String("runs")).toDouble())),
        };
        for (int c = 0; c < kColumnCount; ++c) {
            const QString have = v.r.at(Columns + c).toString();
            if (have != want[c])
                v.add("row", QStringLiteral("test %1: %2 '%3' in the table differs from '%4' in "
                                            "its content (edited)")
                                 .arg(v.id)
                                 .arg(QLatin1String(kVersionColumns[c]), have, want[c]));
        }
    }

    /// The link to the version it replaces (ISO/IEC 17025 7.5.2: an amendment names the
    /// version it replaces, which is kept).
    void checkLink(VersionCheck &v)
    {
        const Row &r = v.r;
        const int version = r.at(Columns + 2).toInt();
        const QJsonValue previous = v.parts.at(7);
        if (version == 1) {
            if (!r.at(PreviousId).isNull() || r.at(TestId).toLongLong() != v.id
                || r.at(Columns + 1).toString() != r.at(Columns).toString() || !previous.isNull())
                v.add("row",
                      QStringLiteral("test %1: a first version with a predecessor (edited)")
                          .arg(v.id));
        } else if (r.at(PrevRow).isNull()) {
            v.add("missing_row", QStringLiteral("test %1 replaces %2, which is missing (deleted)")
                                     .arg(v.id)
                                     .arg(text(r.at(PreviousId))));
        } else if (r.at(PrevVersion).toInt() != version - 1
                   || r.at(PrevTestId).toLongLong() != r.at(TestId).toLongLong()
                   || r.at(PrevTestUuid).toString() != r.at(Columns + 1).toString()
                   || r.at(PrevUuid).toString() != field(previous.toObject(), "uuid")
                   || r.at(PrevSha).toString() != field(previous.toObject(), "sha256")) {
            v.add("row", QStringLiteral("test %1 (version %2) is not linked to the version it "
                                        "replaces, %3 (edited)")
                             .arg(v.id)
                             .arg(version)
                             .arg(text(r.at(PreviousId))));
        }
    }

    /// The file rows against the content's list, in order.
    void checkFileRows(VersionCheck &v)
    {
        const QJsonArray files = v.parts.at(6).toArray();
        QStringList rows = v.r.at(FileRows).toString().split(QChar(0x1e), Qt::SkipEmptyParts);
        std::sort(rows.begin(), rows.end(), [](const QString &a, const QString &b) {
            return a.section(QChar(0x1f), 0, 0).toInt() < b.section(QChar(0x1f), 0, 0).toInt();
        });
        bool same = rows.size() == files.size();
        for (qsizetype k = 0; same && k < files.size(); ++k) {
            const QJsonObject w = files.at(k).toObject();
            same = rows.at(k)
                == QStringList { QString::number(k), field(w, "role"), field(w, "name"),
                                 field(w, "sha256"),
                                 QString::number(
                                     qint64(w.value(QLatin1String("size_bytes")).toDouble())) }
                       .join(QChar(0x1f));
        }
        if (!same)
            v.add("row", QStringLiteral("test %1: its list of files differs from its content "
                                        "(edited or deleted)")
                             .arg(v.id));
    }

    /// The problems of one row of Stmt::VersionVerifyPage.
    std::vector<VerifyProblem> checkVersion(const Row &r)
    {
        VersionCheck v(r);
        if (!checkContentHash(v))
            return std::move(v.out);
        v.parts = QJsonDocument::fromJson(r.at(Parts).toString().toUtf8()).array();
        checkColumns(v);
        checkLink(v);
        checkFileRows(v);
        return std::move(v.out);
    }

    PageProblems checkVersionPage(const VersionPage &page)
    {
        PageProblems found;
        found.reserve(page.size());
        for (const Row &r : page)
            found.push_back(checkVersion(r));
        return found;
    }

    void mergeVersionProblems(VerifyReport &report, const PageProblems &found)
    {
        for (const std::vector<VerifyProblem> &f : found) {
            ++report.versions;
            report.problems.insert(report.problems.end(), f.begin(), f.end());
        }
    }

    /// Every version, page by page: a page is checked on a thread of its own while the next one
    /// is read (the database on this thread; Qt's SHA-256 of the contents, the slowest part, on
    /// the other core). False when a page could not be read.
    bool verifyVersionPages(Db &db, VerifyReport &report)
    {
        std::shared_ptr<VersionPage> inFlight;
        std::future<PageProblems> checking;
        qint64 after = 0;
        for (;;) {
            ArchiveResult<std::vector<Row>> page
                = db.rows(Stmt::VersionVerifyPage, { after, kPage });
            if (checking.valid())
                mergeVersionProblems(report, checking.get());
            if (!page) {
                problem(report, "integrity",
                        QStringLiteral("the tests could not be read: %1").arg(page.error().detail));
                return false;
            }
            if (page->empty())
                break;
            after = page->back().at(0).toLongLong();
            inFlight = std::make_shared<VersionPage>(std::move(*page));
            checking = std::async(std::launch::async,
                                  [inFlight] { return checkVersionPage(*inFlight); });
        }
        return true;
    }

    /// File rows of a test that does not exist.
    void verifyOrphanFileRows(Db &db, VerifyReport &report)
    {
        ArchiveResult<std::vector<Row>> orphans = db.rows(Stmt::OrphanFileRows);
        if (!orphans)
            return;
        for (const Row &r : *orphans)
            problem(report, "row", QStringLiteral("files are listed for test %1, which does not "
                                                  "exist (deleted or added by hand)")
                                       .arg(r.at(0).toLongLong()));
    }

} // namespace

void Archive::verifyVersions(VerifyReport &report)
{
    if (verifyVersionPages(*m_db, report))
        verifyOrphanFileRows(*m_db, report);
}

void Archive::verifySignatures(VerifyReport &report)
{
    report.signers.clear();
    report.signatures = 0;
    QString afterKind;
    qint64 afterId = 0;
    for (;;) {
        ArchiveResult<std::vector<Row>> page
            = m_db->rows(Stmt::SignaturePage, { afterKind, afterId, kPage });
        if (!page) {
            problem(report, "integrity",
                    QStringLiteral("the signatures could not be read: %1").arg(page.error().detail));
            return;
        }
        if (page->empty())
            break;
        for (const Row &r : *page) {
            afterKind = r.at(0).toString();
            afterId = r.at(1).toLongLong();
            const bool isVersion = afterKind == QLatin1String("version");
            const QString what = isVersion ? QStringLiteral("test %1").arg(afterId)
                                           : QStringLiteral("void mark %1").arg(afterId);
            const QByteArray key = QByteArray::fromHex(r.at(2).toString().toLatin1());
            const QString fp = StationKey::fingerprintOf(key);
            const QString when = r.at(4).toString();
            ++report.signatures;
            if (r.at(5).isNull()) {
                problem(report, "signature",
                        QStringLiteral("%1, signed by %2, is missing (deleted)").arg(what, fp));
                continue;
            }
            if (!StationKey::verify(key, wholeContent(r.at(5).toByteArray(), r.value(6)),
                                    QByteArray::fromHex(r.at(3).toString().toLatin1()))) {
                problem(report, "signature",
                        QStringLiteral("%1: its signature by %2 (%3) does not match its content: "
                                       "it was changed after it was signed")
                            .arg(what, fp, when));
                continue;
            }
            VerifyReport::Signer &s = report.signers[fp];
            ++s.count;
            if (s.first.isEmpty() || when < s.first)
                s.first = when;
            if (when > s.last)
                s.last = when;
        }
    }
}

void Archive::verifyVoids(VerifyReport &report)
{
    QSet<qint64> edited;
    qint64 after = 0;
    for (;;) {
        ArchiveResult<std::vector<Row>> page = m_db->rows(Stmt::VoidContentPage, { after, kPage });
        if (!page) {
            problem(report, "integrity",
                    QStringLiteral("the void marks could not be read: %1").arg(page.error().detail));
            return;
        }
        if (page->empty())
            break;
        for (const Row &r : *page) {
            after = r.at(0).toLongLong();
            ++report.voids;
            if (sha256Hex(r.at(1).toByteArray()) == r.at(2).toString().toLatin1())
                continue;
            edited.insert(after);
            problem(report, "content",
                    QStringLiteral("the void mark of test %1: its content does not match its "
                                   "SHA-256 (edited)")
                        .arg(r.at(3).toLongLong()));
        }
    }
    ArchiveResult<std::vector<Row>> rows = m_db->rows(Stmt::VoidMismatches);
    if (!rows) {
        problem(report, "integrity",
                QStringLiteral("the void marks could not be compared: %1").arg(rows.error().detail));
        return;
    }
    for (const Row &r : *rows) {
        const qint64 voidId = r.at(0).toLongLong(), versionId = r.at(1).toLongLong();
        if (edited.contains(voidId))
            continue;
        if (r.at(2).isNull())
            problem(report, "missing_row", QStringLiteral("test %1, voided by mark %2, is missing (deleted)")
                                               .arg(versionId)
                                               .arg(voidId));
        else
            problem(report, "row",
                    QStringLiteral("the void mark of test %1 differs from its content, or names "
                                   "another test (edited)")
                        .arg(versionId));
    }
}

} // namespace brakelab::archive
