// SPDX-License-Identifier: GPL-3.0-or-later
// Archive::uploadTo (docs/archive.md, "A laptop that was offline"): a laptop's folder archive
// uploaded to the station's server. Every version and void mark is known everywhere by its uuid
// (in its content, unique on the server): what the server holds is never sent again, whatever
// happened to an earlier run. An item goes up in one server transaction (its files, its row, its
// chain entry on the server's chain); then it is marked here. A run killed between the two
// leaves an item on the server without its mark: the next run finds it there and only marks it.
#include "core/archive/archive.h"
#include "core/report/text_limits.h"

#include "core/archive/db.h"
#include "core/archive/file_store.h"
#include "core/archive/sql_dialect.h"

#include <QDateTime>
#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSet>

namespace brakelab::archive {

namespace {

    constexpr int kPage = 200;
    const QString kKindVersion = QStringLiteral("version");
    const QString kKindVoid = QStringLiteral("void");

    using core::MessageCode;

    ArchiveError err(ArchiveErrorCode code, MessageCode message, QStringList args = {})
    {
        return ArchiveError::coded(code, message, std::move(args));
    }

    /// The server without the login: one laptop's marks hold whoever uploads.
    QString serverKey(const QString &address)
    {
        ArchiveResult<ServerAddress> a = ServerAddress::parse(address);
        if (!a)
            return address;
        return QStringLiteral("postgresql://%1:%2/%3").arg(a->host).arg(a->port).arg(a->database);
    }

    /// Refusals of the server that concern one item: it is listed and the sync goes on. Any
    /// other error, and a server out of reach, stops the sync.
    bool concernsTheItem(const ArchiveError &e)
    {
        const bool itemCode = e.code == ArchiveErrorCode::PermissionDenied
            || e.code == ArchiveErrorCode::Conflict || e.code == ArchiveErrorCode::InvalidInput
            || e.code == ArchiveErrorCode::Io;
        return itemCode && !e.detail.contains(QLatin1String("cannot reach"));
    }

    /// The first text of `columns` (position in `row`, name) that holds a NUL, as the error of a
    /// save of it: PostgreSQL's text cannot hold one (and Qt's driver would cut the statement
    /// there), so the server is not asked (docs/archive.md, "Limits"). An earlier BrakeLab may
    /// have saved one in a folder archive.
    std::optional<ArchiveError> nulIn(const Row &row,
                                      std::initializer_list<std::pair<int, const char *>> columns)
    {
        for (const auto &[column, name] : columns) {
            std::optional<core::Error> nul
                = core::checkText(QLatin1String(name), row.at(column).toString(), 0);
            if (nul)
                return ArchiveError::coded(ArchiveErrorCode::InvalidInput, nul->message, nul->args);
        }
        return std::nullopt;
    }

} // namespace

/// One run of `archive sync`: the laptop's folder archive, the server, the marks of what went up
/// to this server before, and the report so far.
class Archive::Upload
{
public:
    Upload(Archive &local, Archive &server, const std::function<void(const SyncStep &)> &step)
        : m_local(local)
        , m_server(server)
        , m_step(step)
        , m_key(serverKey(server.folder()))
    {
    }

    /// The uuids marked here as uploaded to this server by an earlier run.
    std::optional<ArchiveError> readMarks();
    /// Every version, oldest first: a version's predecessor always goes up before it.
    std::optional<ArchiveError> uploadVersions()
    {
        return eachUnsynced(Stmt::SyncVersionPage, &Upload::uploadVersion);
    }
    /// Every void mark, after the versions it voids.
    std::optional<ArchiveError> uploadVoids()
    {
        return eachUnsynced(Stmt::SyncVoidPage, &Upload::uploadVoid);
    }

    SyncReport report;

private:
    using Item = std::optional<ArchiveError> (Upload::*)(const Row &, qint64, const QString &);

    /// A version of the laptop on its way up: its row of Stmt::SyncVersionPage, its whole content
    /// and its files with their bytes.
    struct Version {
        const Row &row;
        qint64 localId = 0;
        QString uuid;
        QString testUuid;
        int number = 0;
        QString content;
        QString sha;
        QString previousUuid;
        std::vector<Row> files; ///< Stmt::VersionFiles: position, role, name, sha256, size_bytes
        std::vector<QByteArray> bytes;
    };
    /// Where an item is on the server after its transaction.
    struct Placed {
        qint64 serverId = 0;
        bool uploaded = false; ///< false: it was there already
    };

    std::optional<ArchiveError> eachUnsynced(Stmt pageStatement, Item item);

    std::optional<ArchiveError> uploadVersion(const Row &r, qint64 localId, const QString &uuid);
    std::optional<ArchiveError> readVersion(Version &v) const;
    std::optional<ArchiveError> placeVersion(const Version &v, Placed &placed);
    std::optional<ArchiveError> insertVersion(const Version &v, qint64 id);
    void refuseVersion(const Version &v, const ArchiveError &shown);
    void refuseAfterEarlier(const Version &v);

    std::optional<ArchiveError> uploadVoid(const Row &r, qint64 localId, const QString &uuid);
    std::optional<ArchiveError> placeVoid(const Row &r, const QString &uuid, Placed &placed);
    void refuseVoid(qint64 localId, const ArchiveError &shown);

    std::optional<ArchiveError> copySignature(const QString &kind, const QVariant &localId,
                                              const QVariant &serverId);
    std::optional<ArchiveError> synced(const QString &kind, const QString &uuid, qint64 localId,
                                       const Placed &placed, int &uploads);

    Archive &m_local;
    Archive &m_server;
    const std::function<void(const SyncStep &)> &m_step;
    const QString m_key;      ///< the server, as the marks name it
    QSet<QString> m_marked;   ///< uuids marked as synced to this server before this run
    QSet<QString> m_refusedTests; ///< tests one of whose versions was refused in this run
};

ArchiveResult<SyncReport> Archive::uploadTo(Archive &server,
                                            const std::function<void(const SyncStep &)> &step)
{
    // From a laptop's folder archive to the station's server, never the other way.
    if (isServer() || !server.isServer())
        return err(ArchiveErrorCode::InvalidInput, MessageCode::ArchiveSyncDirection);
    if (m_access == Access::ReadOnly)
        return err(ArchiveErrorCode::ReadOnly, MessageCode::ArchiveSyncReadOnly,
            { QDir::toNativeSeparators(m_folder) });
    Upload upload(*this, server, step);
    if (auto e = upload.readMarks())
        return *e;
    if (auto e = upload.uploadVersions())
        return *e;
    if (auto e = upload.uploadVoids())
        return *e;
    return upload.report;
}

// ---- The marks of what went up ---------------------------------------------------------------

std::optional<ArchiveError> Archive::Upload::readMarks()
{
    ArchiveResult<std::vector<Row>> rows = m_local.m_db->rows(Stmt::SyncedMarks, { m_key });
    if (!rows)
        return rows.error();
    for (const Row &r : *rows)
        m_marked.insert(r.at(0).toString());
    return std::nullopt;
}

/// Every row of a sync page statement in the order of its local id, but those marked as synced
/// before: `item(row, localId, uuid)` returns the error that stops the sync.
std::optional<ArchiveError> Archive::Upload::eachUnsynced(Stmt pageStatement, Item item)
{
    for (qint64 after = 0;;) {
        ArchiveResult<std::vector<Row>> page = m_local.m_db->rows(pageStatement, { after, kPage });
        if (!page)
            return page.error();
        if (page->empty())
            return std::nullopt;
        for (const Row &r : *page) {
            const qint64 localId = r.at(0).toLongLong();
            after = localId;
            const QString uuid = r.at(1).toString();
            if (m_marked.contains(uuid)) {
                ++report.alreadyMarked;
                continue;
            }
            if (auto e = (this->*item)(r, localId, uuid))
                return e;
        }
    }
}

/// An item the server now holds (uploaded, or found there): marked here as synced, counted and
/// shown to `step`.
std::optional<ArchiveError> Archive::Upload::synced(const QString &kind, const QString &uuid,
                                                    qint64 localId, const Placed &placed,
                                                    int &uploads)
{
    Db &db = *m_local.m_db;
    if (auto e = db.write([&]() -> std::optional<ArchiveError> {
            return db.exec(Stmt::InsertSynced, { uuid, kind, m_key, placed.serverId, nowUtc() });
        }))
        return e;
    placed.uploaded ? ++uploads : ++report.alreadyThere;
    if (m_step)
        m_step({ kind, localId, placed.serverId, placed.uploaded });
    return std::nullopt;
}

/// The laptop's seal goes with what it signs (the content is unchanged, so it stays valid).
std::optional<ArchiveError> Archive::Upload::copySignature(const QString &kind,
                                                           const QVariant &localId,
                                                           const QVariant &serverId)
{
    ArchiveResult<std::vector<Row>> sig = m_local.m_db->rows(Stmt::SignatureOf, { kind, localId });
    if (!sig)
        return sig.error();
    if (sig->empty())
        return std::nullopt;
    return m_server.m_db->exec(Stmt::InsertSignature, { kind, serverId, sig->front().at(0),
                                                        sig->front().at(1), sig->front().at(2) });
}

// ---- Versions --------------------------------------------------------------------------------

std::optional<ArchiveError> Archive::Upload::uploadVersion(const Row &r, qint64 localId,
                                                           const QString &uuid)
{
    Version v { r, localId, uuid, r.at(2).toString(), r.at(3).toInt(), {}, {}, {}, {}, {} };
    if (m_refusedTests.contains(v.testUuid)) {
        refuseAfterEarlier(v);
        return std::nullopt;
    }
    if (std::optional<ArchiveError> nul = nulIn(r, { { 6, "plate" }, { 7, "vin" },
                                                     { 8, "make_model" }, { 9, "operator" },
                                                     { 10, "test_site" }, { 11, "station" } })) {
        refuseVersion(v, *nul);
        return std::nullopt;
    }
    if (auto e = readVersion(v))
        return e;
    Placed placed;
    if (auto e = m_server.m_db->write([&] { return placeVersion(v, placed); })) {
        const ArchiveError shown = v.number > 1
            ? m_server.refused(*e, QStringLiteral("upload amended tests"),
                               QStringLiteral("brakelab_supervisor"))
            : m_server.refused(*e, QStringLiteral("save tests"),
                               QStringLiteral("brakelab_operator or brakelab_supervisor"));
        if (!concernsTheItem(*e))
            return shown;
        refuseVersion(v, shown);
        return std::nullopt;
    }
    return synced(kKindVersion, uuid, localId, placed, report.versionsUploaded);
}

/// The version's whole content (its parts put back) and its files' bytes from the laptop.
std::optional<ArchiveError> Archive::Upload::readVersion(Version &v) const
{
    v.content = QString::fromUtf8(wholeContent(v.row.at(14).toString().toUtf8(), v.row.value(16)));
    v.sha = v.row.at(15).toString();
    const QJsonObject json = QJsonDocument::fromJson(v.content.toUtf8()).object();
    v.previousUuid = json.value(QLatin1String("previous")).toObject()
                         .value(QLatin1String("uuid")).toString();
    ArchiveResult<std::vector<Row>> files = m_local.m_db->rows(Stmt::VersionFiles, { v.localId });
    if (!files)
        return files.error();
    v.files = std::move(*files);
    for (const Row &f : v.files) {
        StoredFile stored;
        stored.name = f.at(2).toString();
        stored.sha256Hex = f.at(3).toString().toLatin1();
        ArchiveResult<QByteArray> b = m_local.m_files->bytes(stored);
        if (!b)
            return b.error();
        v.bytes.push_back(std::move(*b));
    }
    return std::nullopt;
}

/// In the server's transaction: the version found there by its uuid (Conflict when its content
/// differs), or its files, its row and its chain entry put there.
std::optional<ArchiveError> Archive::Upload::placeVersion(const Version &v, Placed &placed)
{
    placed.uploaded = false;
    Db &db = *m_server.m_db;
    ArchiveResult<std::vector<Row>> there = db.rows(Stmt::VersionByUuid, { v.uuid });
    if (!there)
        return there.error();
    if (!there->empty()) {
        placed.serverId = there->front().at(0).toLongLong();
        if (there->front().at(2).toString() != v.sha)
            return err(ArchiveErrorCode::Conflict, MessageCode::ArchiveServerOtherContent,
                { QString::number(placed.serverId) });
        return std::nullopt;
    }
    for (std::size_t i = 0; i < v.files.size(); ++i) {
        const Row &f = v.files[i];
        if (auto e = m_server.m_files->keepBytes(f.at(3).toString().toLatin1(),
                                                 f.at(4).toLongLong(), v.bytes[i]))
            return e;
    }
    ArchiveResult<QVariant> next = db.value(Stmt::NextVersionId, {}, 1);
    if (!next)
        return next.error();
    const qint64 id = next->toLongLong();
    if (auto e = insertVersion(v, id))
        return e;
    placed = { id, true };
    return std::nullopt;
}

/// The version's row as `id` on the server, linked to its test and its predecessor there (both
/// uploaded before it), its file rows, its chain entry and its signature.
std::optional<ArchiveError> Archive::Upload::insertVersion(const Version &v, qint64 id)
{
    Db &db = *m_server.m_db;
    qint64 testId = id;
    QVariant previousId(QMetaType::fromType<qint64>());
    if (v.number > 1) {
        ArchiveResult<std::vector<Row>> first = db.rows(Stmt::VersionByUuid, { v.testUuid });
        ArchiveResult<std::vector<Row>> prev = db.rows(Stmt::VersionByUuid, { v.previousUuid });
        if (!first)
            return first.error();
        if (!prev)
            return prev.error();
        if (first->empty() || prev->empty())
            return err(ArchiveErrorCode::Conflict, MessageCode::ArchiveSyncNoPrevious);
        testId = first->front().at(1).toLongLong();
        previousId = prev->front().at(0).toLongLong();
    }
    // The laptop's columns as they are: the original save time, operator, index columns.
    QVariantList values { id, v.uuid, testId, v.testUuid, v.number, previousId };
    for (int c = 4; c <= 13; ++c)
        values << v.row.at(c);
    values << v.content << v.sha;
    if (auto e = m_server.insertVersion(values))
        return e;
    for (const Row &f : v.files)
        if (auto e = db.exec(Stmt::InsertVersionFile,
                             { id, f.at(0), f.at(1), f.at(2), f.at(3), f.at(4) }))
            return e;
    if (auto e = m_server.appendChain(kKindVersion, id, v.sha.toLatin1()))
        return e;
    return copySignature(kKindVersion, v.localId, id);
}

/// A version the server did not take: listed, and the test's later versions are not sent.
void Archive::Upload::refuseVersion(const Version &v, const ArchiveError &shown)
{
    report.refused << QStringLiteral("test %1 (version %2) was not uploaded: %3")
                          .arg(v.localId)
                          .arg(v.number)
                          .arg(shown.detail);
    report.refusals.push_back({ v.localId, v.number, false, shown });
    m_refusedTests.insert(v.testUuid);
}

/// A later version of a test whose earlier version was not taken: listed, not sent.
void Archive::Upload::refuseAfterEarlier(const Version &v)
{
    report.refused << QStringLiteral("test %1 (version %2) was not uploaded: an earlier "
                                     "version of it was not")
                          .arg(v.localId)
                          .arg(v.number);
    report.refusals.push_back({ v.localId, v.number, true, {} });
}

// ---- Void marks ------------------------------------------------------------------------------

std::optional<ArchiveError> Archive::Upload::uploadVoid(const Row &r, qint64 localId,
                                                        const QString &uuid)
{
    if (std::optional<ArchiveError> nul = nulIn(r, { { 3, "operator" }, { 4, "reason" } })) {
        refuseVoid(localId, *nul);
        return std::nullopt;
    }
    Placed placed;
    if (auto e = m_server.m_db->write([&] { return placeVoid(r, uuid, placed); })) {
        const ArchiveError shown = m_server.refused(*e, QStringLiteral("void tests"),
                                                    QStringLiteral("brakelab_supervisor"));
        if (!concernsTheItem(*e))
            return shown;
        refuseVoid(localId, shown);
        return std::nullopt;
    }
    return synced(kKindVoid, uuid, localId, placed, report.voidsUploaded);
}

/// In the server's transaction: the void mark found there by its uuid, or put there on the
/// version it voids (by that version's uuid) with its chain entry and its signature.
std::optional<ArchiveError> Archive::Upload::placeVoid(const Row &r, const QString &uuid,
                                                       Placed &placed)
{
    placed.uploaded = false;
    Db &db = *m_server.m_db;
    const QString sha = r.at(6).toString();
    ArchiveResult<std::vector<Row>> there = db.rows(Stmt::VoidByUuid, { uuid });
    if (!there)
        return there.error();
    if (!there->empty()) {
        placed.serverId = there->front().at(0).toLongLong();
        return std::nullopt;
    }
    ArchiveResult<std::vector<Row>> target = db.rows(Stmt::VersionByUuid, { r.at(7).toString() });
    if (!target)
        return target.error();
    if (target->empty())
        return err(ArchiveErrorCode::Conflict, MessageCode::ArchiveSyncNoVoided);
    ArchiveResult<QVariant> next = db.value(Stmt::NextVoidId, {}, 1);
    if (!next)
        return next.error();
    const qint64 id = next->toLongLong();
    if (auto e = db.exec(Stmt::InsertVoid, { id, uuid, target->front().at(0), r.at(2), r.at(3),
                                             r.at(4), r.at(5), sha }))
        return e;
    if (auto e = m_server.appendChain(kKindVoid, id, sha.toLatin1()))
        return e;
    if (auto e = copySignature(kKindVoid, r.at(0).toLongLong(), id))
        return e;
    placed = { id, true };
    return std::nullopt;
}

/// A void mark the server did not take: listed.
void Archive::Upload::refuseVoid(qint64 localId, const ArchiveError &shown)
{
    report.refused << QStringLiteral("void mark %1 was not uploaded: %2")
                          .arg(localId)
                          .arg(shown.detail);
    report.refusals.push_back({ localId, 0, false, shown });
}

} // namespace brakelab::archive
