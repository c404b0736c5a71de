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
#include "core/archive/sql_dialect.h"

#include <QDateTime>
#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSet>

namespace brakelab::archive {

namespace {

    constexpr int kPage = 200;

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

    /// Refusals of the server that concern one item (the others stop the sync).
    bool concernsTheItem(const ArchiveError &e)
    {
        return e.code == ArchiveErrorCode::PermissionDenied || e.code == ArchiveErrorCode::Conflict
            || e.code == ArchiveErrorCode::InvalidInput || e.code == ArchiveErrorCode::Io;
    }

} // namespace

ArchiveResult<SyncReport> Archive::uploadTo(Archive &server,
                                            const std::function<void(const SyncStep &)> &step)
{
    if (isServer() || !server.isServer())
        return err(ArchiveErrorCode::InvalidInput, MessageCode::ArchiveSyncDirection);
    if (m_access == Access::ReadOnly)
        return err(ArchiveErrorCode::ReadOnly, MessageCode::ArchiveSyncReadOnly,
            { QDir::toNativeSeparators(m_folder) });
    const QString key = serverKey(server.folder());
    SyncReport report;
    QSet<QString> marked;
    {
        ArchiveResult<std::vector<Row>> rows = m_db->rows(Stmt::SyncedMarks, { key });
        if (!rows)
            return rows.error();
        for (const Row &r : *rows)
            marked.insert(r.at(0).toString());
    }
    auto mark = [&](const QString &uuid, const QString &kind, qint64 serverId) {
        return m_db->write([&]() -> std::optional<ArchiveError> {
            return m_db->exec(Stmt::InsertSynced, { uuid, kind, key, serverId, nowUtc() });
        });
    };
    // The laptop's seal goes with what it signs (the content is unchanged, so it stays valid).
    auto copySignature = [&](const QString &kind, const QVariant &localId,
                             const QVariant &serverId) -> std::optional<ArchiveError> {
        ArchiveResult<std::vector<Row>> sig = m_db->rows(Stmt::SignatureOf, { kind, localId });
        if (!sig)
            return sig.error();
        if (sig->empty())
            return std::nullopt;
        return server.m_db->exec(Stmt::InsertSignature, { kind, serverId, sig->front().at(0),
                                                          sig->front().at(1), sig->front().at(2) });
    };
    // A test whose version was refused: its later versions are not sent either.
    QSet<QString> refusedTests;

    // Every row of a sync page statement in the order of its local id, but those marked as synced
    // before: item(row, localId, uuid) returns the error that stops the sync.
    auto eachUnsynced = [&](Stmt pageStatement, const auto &item) -> std::optional<ArchiveError> {
        for (qint64 after = 0;;) {
            ArchiveResult<std::vector<Row>> page = m_db->rows(pageStatement, { after, kPage });
            if (!page)
                return page.error();
            if (page->empty())
                return std::nullopt;
            for (const Row &r : *page) {
                const qint64 localId = r.at(0).toLongLong();
                after = localId;
                const QString uuid = r.at(1).toString();
                if (marked.contains(uuid)) {
                    ++report.alreadyMarked;
                    continue;
                }
                if (auto e = item(r, localId, uuid))
                    return e;
            }
        }
    };
    // An item the server now holds (uploaded, or found there): marked as synced, counted, shown.
    auto synced = [&](const QString &kind, const QString &uuid, qint64 localId, qint64 serverId,
                      bool uploaded, int &uploads) -> std::optional<ArchiveError> {
        if (auto e = mark(uuid, kind, serverId))
            return e;
        uploaded ? ++uploads : ++report.alreadyThere;
        if (step)
            step({ kind, localId, serverId, uploaded });
        return std::nullopt;
    };

    // A version the server did not take: listed, and the test's later versions are not sent.
    auto refuse = [&](qint64 localId, int version, const QString &testUuid,
                      const ArchiveError &shown) {
        report.refused << QStringLiteral("test %1 (version %2) was not uploaded: %3")
                              .arg(localId)
                              .arg(version)
                              .arg(shown.detail);
        report.refusals.push_back({ localId, version, false, shown });
        refusedTests.insert(testUuid);
    };

    // ---- Versions, oldest first (a version's predecessor always goes up before it) ----------
    const auto uploadVersion = [&](const Row &r, qint64 localId,
                                   const QString &uuid) -> std::optional<ArchiveError> {
        const QString testUuid = r.at(2).toString();
        const int version = r.at(3).toInt();
        if (refusedTests.contains(testUuid)) {
            report.refused << QStringLiteral("test %1 (version %2) was not uploaded: an earlier "
                                             "version of it was not")
                                  .arg(localId)
                                  .arg(version);
            report.refusals.push_back({ localId, version, true, {} });
            return std::nullopt;
        }
        // A NUL in a row an earlier BrakeLab saved: PostgreSQL's text cannot hold it (and Qt's
        // driver would cut the statement there), so the server is not asked (docs/archive.md,
        // "Limits").
        static const char *const kColumns[] = { "plate", "vin", "make_model", "operator",
                                                "test_site", "station" };
        for (int c = 6; c <= 11; ++c) {
            std::optional<core::Error> nul = core::checkText(
                QLatin1String(kColumns[c - 6]), r.at(c).toString(), 0);
            if (!nul)
                continue;
            const ArchiveError shown
                = ArchiveError::coded(ArchiveErrorCode::InvalidInput, nul->message, nul->args);
            refuse(localId, version, testUuid, shown);
            return std::nullopt;
        }
        const QString content
            = QString::fromUtf8(wholeContent(r.at(14).toString().toUtf8(), r.value(16)));
        const QString sha = r.at(15).toString();
        const QJsonObject json = QJsonDocument::fromJson(content.toUtf8()).object();
        const QString previousUuid = json.value(QLatin1String("previous")).toObject()
                                         .value(QLatin1String("uuid")).toString();
        ArchiveResult<std::vector<Row>> files = m_db->rows(Stmt::VersionFiles, { localId });
        if (!files)
            return files.error();
        std::vector<QByteArray> bytes;
        for (const Row &f : *files) {
            ArchiveResult<QByteArray> b = m_store.get(f.at(3).toString().toLatin1());
            if (!b)
                return b.error();
            bytes.push_back(std::move(*b));
        }
        qint64 serverId = 0;
        bool uploaded = false;
        auto e = server.m_db->write([&]() -> std::optional<ArchiveError> {
            uploaded = false;
            ArchiveResult<std::vector<Row>> there = server.m_db->rows(Stmt::VersionByUuid, { uuid });
            if (!there)
                return there.error();
            if (!there->empty()) {
                serverId = there->front().at(0).toLongLong();
                if (there->front().at(2).toString() != sha)
                    return err(ArchiveErrorCode::Conflict, MessageCode::ArchiveServerOtherContent,
                        { QString::number(serverId) });
                return std::nullopt;
            }
            for (std::size_t i = 0; i < files->size(); ++i) {
                const Row &f = (*files)[i];
                if (auto e2 = server.m_db->exec(Stmt::StorePut,
                                                { f.at(3).toString(), f.at(4).toLongLong(), bytes[i] }))
                    return e2;
            }
            ArchiveResult<QVariant> next = server.m_db->value(Stmt::NextVersionId, {}, 1);
            if (!next)
                return next.error();
            const qint64 id = next->toLongLong();
            qint64 testId = id;
            QVariant previousId(QMetaType::fromType<qint64>());
            if (version > 1) {
                ArchiveResult<std::vector<Row>> first = server.m_db->rows(Stmt::VersionByUuid, { testUuid });
                ArchiveResult<std::vector<Row>> prev = server.m_db->rows(Stmt::VersionByUuid, { previousUuid });
                if (!first)
                    return first.error();
                if (!prev)
                    return prev.error();
                if (first->empty() || prev->empty())
                    return err(ArchiveErrorCode::Conflict, MessageCode::ArchiveSyncNoPrevious);
                testId = first->front().at(1).toLongLong();
                previousId = prev->front().at(0).toLongLong();
            }
            QVariantList values { id, uuid, testId, testUuid, version, previousId };
            for (int c = 4; c <= 13; ++c)
                values << r.at(c);
            values << content << sha;
            if (auto e2 = server.insertVersion(values))
                return e2;
            for (const Row &f : *files)
                if (auto e2 = server.m_db->exec(Stmt::InsertVersionFile,
                                                { id, f.at(0), f.at(1), f.at(2), f.at(3), f.at(4) }))
                    return e2;
            if (auto e2 = server.appendChain(QStringLiteral("version"), id, sha.toLatin1()))
                return e2;
            if (auto e2 = copySignature(QStringLiteral("version"), localId, id))
                return e2;
            serverId = id;
            uploaded = true;
            return std::nullopt;
        });
        if (e) {
            const ArchiveError shown = version > 1
                ? server.refused(*e, QStringLiteral("upload amended tests"), QStringLiteral("brakelab_supervisor"))
                : server.refused(*e, QStringLiteral("save tests"),
                                 QStringLiteral("brakelab_operator or brakelab_supervisor"));
            if (!concernsTheItem(*e) || e->detail.contains(QLatin1String("cannot reach")))
                return shown;
            refuse(localId, version, testUuid, shown);
            return std::nullopt;
        }
        return synced(QStringLiteral("version"), uuid, localId, serverId, uploaded,
                      report.versionsUploaded);
    };
    if (auto e = eachUnsynced(Stmt::SyncVersionPage, uploadVersion))
        return *e;

    // ---- Void marks -------------------------------------------------------------------------
    const auto uploadVoid = [&](const Row &r, qint64 localId,
                                const QString &uuid) -> std::optional<ArchiveError> {
        const QString sha = r.at(6).toString();
        const QString versionUuid = r.at(7).toString();
        for (const auto &[column, name] : { std::pair { 3, "operator" }, std::pair { 4, "reason" } }) {
            std::optional<core::Error> nul
                = core::checkText(QLatin1String(name), r.at(column).toString(), 0);
            if (!nul)
                continue;
            const ArchiveError shown
                = ArchiveError::coded(ArchiveErrorCode::InvalidInput, nul->message, nul->args);
            report.refused << QStringLiteral("void mark %1 was not uploaded: %2")
                                  .arg(localId)
                                  .arg(shown.detail);
            report.refusals.push_back({ localId, 0, false, shown });
            return std::nullopt;
        }
        qint64 serverId = 0;
        bool uploaded = false;
        auto e = server.m_db->write([&]() -> std::optional<ArchiveError> {
            uploaded = false;
            ArchiveResult<std::vector<Row>> there = server.m_db->rows(Stmt::VoidByUuid, { uuid });
            if (!there)
                return there.error();
            if (!there->empty()) {
                serverId = there->front().at(0).toLongLong();
                return std::nullopt;
            }
            ArchiveResult<std::vector<Row>> target = server.m_db->rows(Stmt::VersionByUuid, { versionUuid });
            if (!target)
                return target.error();
            if (target->empty())
                return err(ArchiveErrorCode::Conflict, MessageCode::ArchiveSyncNoVoided);
            ArchiveResult<QVariant> next = server.m_db->value(Stmt::NextVoidId, {}, 1);
            if (!next)
                return next.error();
            const qint64 id = next->toLongLong();
            if (auto e2 = server.m_db->exec(Stmt::InsertVoid,
                                            { id, uuid, target->front().at(0), r.at(2), r.at(3),
                                              r.at(4), r.at(5), sha }))
                return e2;
            if (auto e2 = server.appendChain(QStringLiteral("void"), id, sha.toLatin1()))
                return e2;
            if (auto e2 = copySignature(QStringLiteral("void"), localId, id))
                return e2;
            serverId = id;
            uploaded = true;
            return std::nullopt;
        });
        if (e) {
            const ArchiveError shown
                = server.refused(*e, QStringLiteral("void tests"), QStringLiteral("brakelab_supervisor"));
            if (!concernsTheItem(*e) || e->detail.contains(QLatin1String("cannot reach")))
                return shown;
            report.refused << QStringLiteral("void mark %1 was not uploaded: %2")
                                  .arg(localId)
                                  .arg(shown.detail);
            report.refusals.push_back({ localId, 0, false, shown });
            return std::nullopt;
        }
        return synced(QStringLiteral("void"), uuid, localId, serverId, uploaded,
                      report.voidsUploaded);
    };
    if (auto e = eachUnsynced(Stmt::SyncVoidPage, uploadVoid))
        return *e;
    return report;
}

} // namespace brakelab::archive
