// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/archive/archive.h"

#include "core/archive/db.h"
#include "core/archive/file_store.h"
#include "core/archive/sql_dialect.h"
#include "core/report/text_limits.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QSaveFile>
#include <QSet>
#include <QUuid>

#ifdef Q_OS_UNIX
#include <fcntl.h>
#include <pwd.h>
#include <sys/stat.h>
#include <unistd.h>
#endif

namespace brakelab::archive {

namespace {

    const QString kVersionFormat = QStringLiteral("brakelab-archive-version");
    const QString kVoidFormat = QStringLiteral("brakelab-archive-void");
    constexpr int kContentFormatVersion = 1;
    const QString kKindVersion = QStringLiteral("version");
    const QString kKindVoid = QStringLiteral("void");
    /// Substring searches that match at most this many tests go through the trigram index.
    constexpr int kIndexedSearchCap = 1000;

    using core::MessageCode;

    ArchiveError err(ArchiveErrorCode code, MessageCode message, QStringList args = {})
    {
        return ArchiveError::coded(code, message, std::move(args));
    }

    QString str(const QJsonObject &o, const char *key)
    {
        return o.value(QLatin1String(key)).toString();
    }

    /// The test date the archive sorts and filters by: the form's date, else the save time, as
    /// local date-time without offset ("2026-01-06T15:33:00").
    QString testDate(const QJsonObject &meta, const QString &createdUtc)
    {
        const QDateTime t = QDateTime::fromString(str(meta, "test_time"), Qt::ISODate);
        if (t.isValid())
            return t.toString(QStringLiteral("yyyy-MM-ddTHH:mm:ss"));
        return parseUtc(createdUtc).toLocalTime().toString(QStringLiteral("yyyy-MM-ddTHH:mm:ss"));
    }

    /// Binds `values` to a fragment: one value to every placeholder, or one per placeholder.
    void bindFragment(const QString &fragment, const QVariantList &values, QVariantList &out)
    {
        const qsizetype n = fragment.count(u'?');
        if (values.size() == n) {
            out += values;
        } else {
            for (qsizetype i = 0; i < n; ++i)
                out.append(values.value(0));
        }
    }

    QJsonValue nullable(const QString &s)
    {
        return s.isEmpty() ? QJsonValue(QJsonValue::Null) : QJsonValue(s);
    }

    const char *const kRoleNames[] = { "operator", "supervisor", "auditor" };

    /// The keys whose values a folder archive keeps compressed (schema 6): a run's checks and
    /// its uncertainty with every budget, most of a content's bytes.
    const QByteArray kPartKeys[] = { QByteArrayLiteral("\"checks\":"),
                                     QByteArrayLiteral("\"uncertainty\":") };

    /// The end of the JSON array or object that starts at `i`, or -1.
    qsizetype endOfValue(const QByteArray &s, qsizetype i)
    {
        int depth = 0;
        bool inString = false;
        for (; i < s.size(); ++i) {
            const char c = s.at(i);
            if (inString) {
                if (c == '\\')
                    ++i;
                else if (c == '"')
                    inString = false;
            } else if (c == '"') {
                inString = true;
            } else if (c == '[' || c == '{') {
                ++depth;
            } else if ((c == ']' || c == '}') && --depth == 0) {
                return i + 1;
            }
        }
        return -1;
    }

    /// The next key of kPartKeys at or after `from`: its position and length, or -1.
    std::pair<qsizetype, qsizetype> nextPartKey(const QByteArray &s, qsizetype from)
    {
        qsizetype at = -1, length = 0;
        for (const QByteArray &k : kPartKeys) {
            const qsizetype i = s.indexOf(k, from);
            if (i >= 0 && (at < 0 || i < at)) {
                at = i;
                length = k.size();
            }
        }
        return { at, length };
    }

    /// The texts of a save or a void against their limits (docs/archive.md, "Limits"): the
    /// archive is fed by the form, the CLI and sync alike, and keeps nothing it could not print,
    /// index or hold on the server (PostgreSQL's text has no NUL).
    std::optional<ArchiveError> checkTexts(const QJsonObject &meta, const QString &reason,
                                           const QString &operatorName)
    {
        std::optional<core::Error> e = core::checkTextFields(meta);
        if (!e)
            e = core::checkText(QStringLiteral("reason"), reason, core::kMaxReasonLength);
        if (!e)
            e = core::checkText(QStringLiteral("operator"), operatorName,
                                core::textFieldLimit(QLatin1StringView("operator")));
        if (!e)
            return std::nullopt;
        return err(ArchiveErrorCode::InvalidInput, e->message, e->args);
    }

    /// A new folder archive is the owner's alone (docs/archive.md, "Rights of a folder
    /// archive"): the folder 0700 and the database 0600 from their creation (SQLite gives its
    /// -wal and -shm files the database's mode). An existing folder or database keeps its mode.
    bool createOwnerOnly(const QString &folder, const QString &dbFile)
    {
        if (!QFileInfo::exists(folder)) {
            if (!QDir().mkpath(QFileInfo(folder).absolutePath()))
                return false;
#ifdef Q_OS_UNIX
            if (::mkdir(QFile::encodeName(folder).constData(), 0700) != 0 && errno != EEXIST)
                return false;
#else
            if (!QDir().mkdir(folder) && !QFileInfo(folder).isDir())
                return false;
#endif
        }
        if (!QFileInfo(folder).isDir())
            return false;
#ifdef Q_OS_UNIX
        if (!QFileInfo::exists(dbFile) && QFileInfo(folder).isWritable()) {
            // An empty file is a new database to SQLite.
            const int fd = ::open(QFile::encodeName(dbFile).constData(),
                                  O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
            if (fd >= 0)
                ::close(fd);
        }
#else
        Q_UNUSED(dbFile);
#endif
        return true;
    }

    /// The file list of a version's content: name, role, format, SHA-256 and size of each file.
    QJsonArray fileList(const NewTest &test)
    {
        QJsonArray files;
        for (const NewFile &f : test.files) {
            QJsonObject o;
            o[QLatin1String("name")] = f.name;
            o[QLatin1String("role")] = f.role;
            o[QLatin1String("format")] = f.format;
            o[QLatin1String("sha256")] = QString::fromLatin1(f.sha256Hex);
            o[QLatin1String("size_bytes")] = double(f.sizeBytes);
            files.append(o);
        }
        return files;
    }

    /// Where a new version stands in its test (ISO/IEC 17025 7.5.2: an amendment is a new
    /// version that names the one it replaces).
    struct Lineage {
        qint64 testId = 0;
        QString testUuid;
        int version = 1;
        QVariant previousId { QMetaType::fromType<qint64>() }; ///< NULL: the test's first version
        QJsonValue previous { QJsonValue::Null }; ///< the replaced version's uuid and sha256
    };

    /// In the save's transaction: the lineage of the version after `replaces`, which must be
    /// the current version of its test and not void (NotFound, Conflict).
    ArchiveResult<Lineage> lineageAfter(Db &db, qint64 replaces)
    {
        ArchiveResult<std::vector<Row>> prev = db.rows(Stmt::VersionById, { replaces });
        if (!prev)
            return prev.error();
        if (prev->empty())
            return err(ArchiveErrorCode::NotFound, MessageCode::ArchiveNoTest,
                { QString::number(replaces) });
        const Row &p = prev->front();
        ArchiveResult<QVariant> successor = db.value(Stmt::VersionSuccessor, { replaces });
        if (!successor)
            return successor.error();
        if (successor->isValid() && !successor->isNull())
            return err(ArchiveErrorCode::Conflict, MessageCode::ArchiveReplacedAmend,
                { QString::number(replaces), QString::number(successor->toLongLong()) });
        ArchiveResult<std::vector<Row>> voided = db.rows(Stmt::VoidOfVersion, { replaces });
        if (!voided)
            return voided.error();
        if (!voided->empty())
            return err(ArchiveErrorCode::Conflict, MessageCode::ArchiveVoidNotAmended,
                { QString::number(replaces) });
        Lineage l;
        l.testId = p.at(2).toLongLong();
        l.testUuid = p.at(3).toString();
        l.version = p.at(4).toInt() + 1;
        l.previousId = replaces;
        QJsonObject prevRef;
        prevRef[QLatin1String("uuid")] = p.at(1).toString();
        prevRef[QLatin1String("sha256")] = p.at(8).toString();
        l.previous = prevRef;
        return l;
    }

    /// A new version's content (docs/archive.md, "What a test holds"): the test as saved, where
    /// it stands in its test, its files, its summary and its amendment (NULL: none).
    QJsonObject versionContent(const NewTest &test, const QString &uuid, const QString &created,
                               const Lineage &lineage, const QJsonArray &files,
                               const QJsonObject &summary, const QJsonValue &amendment)
    {
        QJsonObject c;
        c[QLatin1String("format")] = kVersionFormat;
        c[QLatin1String("format_version")] = kContentFormatVersion;
        c[QLatin1String("uuid")] = uuid;
        c[QLatin1String("test_uuid")] = lineage.testUuid;
        c[QLatin1String("version")] = lineage.version;
        c[QLatin1String("previous")] = lineage.previous;
        c[QLatin1String("created_utc")] = created;
        c[QLatin1String("software")] = test.software;
        c[QLatin1String("record_language")] = nullable(test.recordLanguage);
        c[QLatin1String("record_number")] = nullable(test.recordNumber);
        c[QLatin1String("meta")] = test.meta;
        c[QLatin1String("settings")] = test.settings;
        c[QLatin1String("analysis")] = test.analysis;
        c[QLatin1String("files")] = files;
        c[QLatin1String("summary")] = summary;
        c[QLatin1String("amendment")] = amendment;
        return c;
    }

} // namespace

// ---- Opening ---------------------------------------------------------------------------------

Archive::Archive(QString folder, Access access, std::unique_ptr<Db> db,
                 std::unique_ptr<FileStore> files)
    : m_folder(std::move(folder))
    , m_access(access)
    , m_db(std::move(db))
    , m_files(std::move(files))
{
}

Archive::~Archive() = default;

QString Archive::databasePath() const
{
    return m_folder + u'/' + databaseFileName();
}

bool Archive::isServer() const
{
    return m_db->dialect().server;
}

const ContentStore &Archive::store() const
{
    static const ContentStore none { QString() };
    const auto *folder = dynamic_cast<const FolderFileStore *>(m_files.get());
    return folder ? folder->contentStore() : none;
}

QString systemLogin()
{
    for (const char *var : { "USER", "LOGNAME", "USERNAME" }) {
        const QString u = qEnvironmentVariable(var);
        if (!u.isEmpty())
            return u;
    }
#ifdef Q_OS_UNIX
    if (const passwd *pw = ::getpwuid(::getuid()))
        return QString::fromLocal8Bit(pw->pw_name);
#endif
    return QString();
}

ArchiveResult<std::unique_ptr<Archive>> Archive::openServer(const QString &location,
                                                            Access access,
                                                            const QString &password, bool init)
{
    ArchiveResult<ServerAddress> address = ServerAddress::parse(location);
    if (!address)
        return address.error();
    ArchiveResult<std::unique_ptr<Db>> db = Db::openServer(
        *address, password,
        access == Access::ReadWrite ? Db::Access::ReadWrite : Db::Access::ReadOnly,
        postgresDialect());
    if (!db)
        return db.error();
    auto files = std::make_unique<TableFileStore>(**db, address->toString());
    std::unique_ptr<Archive> a(
        new Archive(address->toString(), access, std::move(*db), std::move(files)));
    ArchiveResult<QVariant> login = a->m_db->value(Stmt::SessionUser);
    if (!login)
        return login.error();
    a->m_login = login->toString();
    if (auto e = a->prepareSchema(init))
        return *e;
    if (init)
        for (const QString &sql : a->m_db->dialect().serverRoles)
            if (auto e = a->m_db->execText(sql))
                return *e;
    return a;
}

ArchiveResult<std::unique_ptr<Archive>> Archive::initServer(const QString &address,
                                                            const QString &password)
{
    if (!ServerAddress::isServer(address))
        return err(ArchiveErrorCode::InvalidInput, MessageCode::ArchiveInitNeedsServer);
    return openServer(address, Access::ReadWrite, password, true);
}

QStringList Archive::serverRoles()
{
    QStringList out;
    for (const char *r : kRoleNames)
        out << QString::fromLatin1(r);
    return out;
}

std::optional<ArchiveError> Archive::grant(const QString &login, const QString &role)
{
    // A backend without roles (a folder archive: whoever may write the folder saves).
    if (m_db->dialect().text(Stmt::GrantRole).isEmpty())
        return err(ArchiveErrorCode::InvalidInput, MessageCode::ArchiveNoRolesInFolder);
    if (!serverRoles().contains(role))
        return err(ArchiveErrorCode::InvalidInput, MessageCode::ArchiveUnknownRole, { role });
    ArchiveResult<std::vector<Row>> exists = m_db->rows(Stmt::LoginKnown, { login });
    if (!exists)
        return exists.error();
    if (exists->empty())
        return err(ArchiveErrorCode::NotFound, MessageCode::ArchiveNoLogin, { m_folder, login });
    // Into the role asked for, out of the other two; the server writes each statement.
    for (const QString &r : serverRoles()) {
        ArchiveResult<std::vector<Row>> text
            = m_db->rows(r == role ? Stmt::GrantRole : Stmt::RevokeRole,
                         { QStringLiteral("brakelab_") + r, login });
        if (!text)
            return text.error();
        if (auto e = m_db->execText(text->front().front().toString()))
            return e;
    }
    return std::nullopt;
}

ArchiveResult<QStringList> Archive::rolesOf(const QString &login)
{
    if (m_db->dialect().text(Stmt::LoginRoles).isEmpty())
        return QStringList {}; // a backend without roles
    ArchiveResult<std::vector<Row>> rows = m_db->rows(Stmt::LoginRoles, { login });
    if (!rows)
        return rows.error();
    QStringList out;
    for (const Row &r : *rows)
        out << r.at(0).toString().mid(int(qstrlen("brakelab_")));
    return out;
}

ArchiveError Archive::refused(const ArchiveError &e, const QString &action,
                              const QString &role) const
{
    if (e.code != ArchiveErrorCode::PermissionDenied
        || e.message != MessageCode::ArchiveServerRefuses
        || !e.args.value(1).contains(QLatin1String("permission denied")))
        return e;
    return err(ArchiveErrorCode::PermissionDenied, MessageCode::ArchiveRoleNeeded,
        { m_folder, m_login, action, role, e.args.value(1) });
}

ArchiveResult<std::unique_ptr<Archive>> Archive::open(const QString &path, Access access,
                                                      const QString &password)
{
    if (ServerAddress::isServer(path))
        return openServer(path, access, password, false);
    QString folder = QDir::cleanPath(QFileInfo(path).absoluteFilePath());
    if (QFileInfo(folder).isFile()) {
        if (QFileInfo(folder).fileName() != databaseFileName())
            return err(ArchiveErrorCode::NotAnArchive, MessageCode::ArchiveIsAFile,
                { QDir::toNativeSeparators(folder), databaseFileName() });
        folder = QFileInfo(folder).absolutePath();
    } else if (!QFileInfo::exists(folder) && QFileInfo(folder).fileName() == databaseFileName()) {
        // DIR/archive.sqlite of a new archive is that file in DIR, not a folder of that name.
        folder = QFileInfo(folder).absolutePath();
    }
    const QString dbFile = folder + u'/' + databaseFileName();
    const QString shown = QDir::toNativeSeparators(folder);
    if (access == Access::ReadWrite) {
        if (!createOwnerOnly(folder, dbFile))
            return err(QFileInfo(QFileInfo(folder).absolutePath()).isWritable()
                    ? ArchiveErrorCode::Io
                    : ArchiveErrorCode::ReadOnly,
                MessageCode::ArchiveFolderNotCreated, { shown });
        // The database's journal files are created beside it, and the store too.
        if (!QFileInfo(folder).isWritable()
            || (QFileInfo::exists(dbFile) && !QFileInfo(dbFile).isWritable()))
            return err(ArchiveErrorCode::ReadOnly, MessageCode::ArchiveFolderReadOnly, { shown });
    } else if (!QFileInfo::exists(dbFile)) {
        return err(ArchiveErrorCode::NotFound, MessageCode::ArchiveNone, { shown });
    }
    ArchiveResult<std::unique_ptr<Db>> db = Db::open(
        dbFile, access == Access::ReadWrite ? Db::Access::ReadWrite : Db::Access::ReadOnly,
        sqliteDialect());
    if (!db)
        return db.error();
    std::unique_ptr<Archive> a(new Archive(folder, access, std::move(*db),
                                           std::make_unique<FolderFileStore>(
                                               folder + QStringLiteral("/store"))));
    a->m_login = systemLogin();
    if (a->m_login.isEmpty())
        a->m_login = QStringLiteral("unknown");
    if (auto e = a->prepareSchema(true))
        return *e;
    return a;
}

ArchiveResult<std::unique_ptr<Archive>> Archive::openExisting(const QString &path,
                                                              const QString &password)
{
    // The server decides what the login may do; the connection is read-write.
    if (ServerAddress::isServer(path))
        return openServer(path, Access::ReadWrite, password, false);
    QString folder = QFileInfo(path).absoluteFilePath();
    if (QFileInfo(folder).isFile()
        || (!QFileInfo::exists(folder) && QFileInfo(folder).fileName() == databaseFileName()))
        folder = QFileInfo(folder).absolutePath();
    if (!QFileInfo::exists(folder + u'/' + databaseFileName()))
        return err(ArchiveErrorCode::NotFound, MessageCode::ArchiveNone,
            { QDir::toNativeSeparators(folder) });
    ArchiveResult<std::unique_ptr<Archive>> a = open(folder, Access::ReadWrite);
    if (!a && a.error().code == ArchiveErrorCode::ReadOnly)
        return open(folder, Access::ReadOnly);
    return a;
}

namespace {

    /// The schema version this database was written with: 0 for a database without the meta
    /// table (a new one, or not an archive), NotAnArchive when its version is unreadable.
    ArchiveResult<int> storedSchemaVersion(Db &db, const QString &shownDatabase)
    {
        ArchiveResult<QVariant> has = db.value(Stmt::HasMetaTable);
        if (!has)
            return has.error();
        if (has->toInt() == 0)
            return 0;
        ArchiveResult<QVariant> v = db.value(Stmt::MetaGet, { QStringLiteral("schema_version") });
        if (!v)
            return v.error();
        bool ok = false;
        const int n = v->toString().toInt(&ok);
        if (!ok || n < 1)
            return err(ArchiveErrorCode::NotAnArchive, MessageCode::ArchiveNoSchemaVersion,
                { shownDatabase });
        return n;
    }

    /// The error of a database whose version could not be read, in words of the file opened.
    ArchiveError unreadableSchema(ArchiveError e, const QString &shownDatabase)
    {
        if (e.code == ArchiveErrorCode::NotAnArchive || e.code == ArchiveErrorCode::Corrupt)
            e = err(e.code, MessageCode::ArchiveNotArchiveOrDamaged, { shownDatabase, e.detail });
        return e;
    }

    /// A server archive is created by `archive init` only: the refusal to open one that is not
    /// created, or is of an older schema.
    ArchiveError serverNotReady(const QString &address, int found, int current)
    {
        return found == 0
            ? err(ArchiveErrorCode::NotAnArchive, MessageCode::ArchiveServerNotCreated, { address })
            : err(ArchiveErrorCode::NotAnArchive, MessageCode::ArchiveServerOldSchema,
                { address, QString::number(found), QString::number(current) });
    }

    /// The refusal to create or upgrade a folder archive opened read-only.
    ArchiveError readOnlyNotReady(const QString &shownFolder, int found, int current)
    {
        return found == 0
            ? err(ArchiveErrorCode::ReadOnly, MessageCode::ArchiveFolderHoldsNone, { shownFolder })
            : err(ArchiveErrorCode::ReadOnly, MessageCode::ArchiveNeedsUpgrade,
                { shownFolder, QString::number(found), QString::number(current) });
    }

    /// A new, empty database gets the dialect's settings of a new archive; one that holds other
    /// tables is not ours.
    std::optional<ArchiveError> prepareEmpty(Db &db, const QString &shownDatabase)
    {
        ArchiveResult<QVariant> objects = db.value(Stmt::CountObjects, {}, 0);
        if (!objects)
            return objects.error();
        if (objects->toInt() > 0)
            return err(ArchiveErrorCode::NotAnArchive, MessageCode::ArchiveForeignDatabase,
                { shownDatabase });
        for (const QString &sql : db.dialect().onCreate)
            if (auto e = db.execText(sql))
                return e;
        return std::nullopt;
    }

    /// A new archive's meta rows: its schema version, uuid, creation time and software.
    std::optional<ArchiveError> writeNewMeta(Db &db, int current)
    {
        const std::pair<QString, QString> meta[] = {
            { QStringLiteral("schema_version"), QString::number(current) },
            { QStringLiteral("archive_uuid"), QUuid::createUuid().toString(QUuid::WithoutBraces) },
            { QStringLiteral("created_utc"), nowUtc() },
            { QStringLiteral("created_by"), QStringLiteral("BrakeLab " BRAKELAB_VERSION) },
        };
        for (const auto &[key, value] : meta)
            if (auto e = db.exec(Stmt::MetaPut, { key, value }))
                return e;
        return std::nullopt;
    }

    /// Creates or upgrades the schema to `current` in one transaction; another process may be
    /// doing the same: the version is read again under the write lock.
    std::optional<ArchiveError> migrate(Db &db, int current, const QString &shownDatabase)
    {
        return db.write([&]() -> std::optional<ArchiveError> {
            ArchiveResult<int> v = storedSchemaVersion(db, shownDatabase);
            if (!v)
                return v.error();
            for (int i = *v; i < current; ++i)
                for (const QString &sql : db.dialect().migrations[std::size_t(i)])
                    if (auto e = db.execText(sql))
                        return e;
            if (*v == 0)
                return writeNewMeta(db, current);
            if (*v < current)
                return db.exec(Stmt::MetaSetVersion, { QString::number(current) });
            return std::nullopt;
        });
    }

} // namespace

std::optional<ArchiveError> Archive::prepareSchema(bool create)
{
    const Dialect &d = m_db->dialect();
    const int current = d.schemaVersion();
    const QString shownDatabase = QDir::toNativeSeparators(databasePath());
    // Before any other query: the version this database was written with.
    ArchiveResult<int> found = storedSchemaVersion(*m_db, shownDatabase);
    if (!found)
        return unreadableSchema(found.error(), shownDatabase);
    m_openedSchemaVersion = *found;
    if (*found > current)
        return err(ArchiveErrorCode::NewerSchema, MessageCode::ArchiveNewerSchema,
            { QDir::toNativeSeparators(m_folder), QString::number(*found), QString::number(current),
                QStringLiteral(BRAKELAB_VERSION) });
    if (m_access == Access::ReadWrite && *found > 0)
        for (const QString &sql : d.onOpenWrite)
            if (auto e = m_db->execText(sql); e && e->code != ArchiveErrorCode::Busy)
                return e;
    if (*found == current) {
        m_schemaVersion = current;
        return std::nullopt;
    }
    if (!create)
        return serverNotReady(m_folder, *found, current);
    if (m_access == Access::ReadOnly)
        return readOnlyNotReady(QDir::toNativeSeparators(m_folder), *found, current);
    if (*found == 0)
        if (auto e = prepareEmpty(*m_db, shownDatabase))
            return e;
    if (auto e = migrate(*m_db, current, shownDatabase))
        return e;
    m_schemaVersion = current;
    return std::nullopt;
}

// ---- Saving ----------------------------------------------------------------------------------

std::optional<ArchiveError> Archive::checkFiles(const NewTest &test)
{
    int logs = 0;
    QSet<QString> roles;
    for (const NewFile &f : test.files) {
        if (f.role == QLatin1String("log"))
            ++logs;
        else if (f.role != QLatin1String("record"))
            return err(
                ArchiveErrorCode::InvalidInput, MessageCode::ArchiveFileRole, { f.name, f.role });
        if (f.name.isEmpty() || f.name.contains(u'/') || f.name.contains(u'\\')
            || f.name.contains(QChar(u'\0')))
            return err(ArchiveErrorCode::InvalidInput, MessageCode::ArchiveNotFileName, { f.name });
        if (!isSha256Hex(f.sha256Hex))
            return err(ArchiveErrorCode::InvalidInput, MessageCode::ArchiveFileNoSha, { f.name });
    }
    if (logs == 0)
        return err(ArchiveErrorCode::InvalidInput, MessageCode::ArchiveNoLog);
    if (test.analysis.size() != logs)
        return err(ArchiveErrorCode::InvalidInput, MessageCode::ArchiveLogsResults,
            { QString::number(logs), QString::number(test.analysis.size()) });
    return std::nullopt;
}

std::optional<std::pair<QByteArray, QByteArray>> Archive::splitContent(const QByteArray &content)
{
    // A key in canonical JSON cannot be inside a string (its quotes would be escaped there).
    QByteArray stored, parts;
    stored.reserve(content.size() / 3);
    qsizetype from = 0;
    int n = 0;
    for (;;) {
        const auto [at, length] = nextPartKey(content, from);
        if (at < 0)
            break;
        const qsizetype value = at + length;
        const char c = value < content.size() ? content.at(value) : 0;
        const qsizetype end = c == '[' || c == '{' ? endOfValue(content, value) : -1;
        if (end < 0) {
            stored += QByteArrayView(content).sliced(from, value - from);
            from = value;
            continue;
        }
        stored += QByteArrayView(content).sliced(from, value - from);
        stored += '0';
        if (n++ > 0)
            parts += '\n';
        parts += QByteArrayView(content).sliced(value, end - value);
        from = end;
    }
    if (n == 0)
        return std::nullopt;
    stored += QByteArrayView(content).sliced(from);
    std::pair<QByteArray, QByteArray> out { stored, qCompress(parts) };
    if (wholeContent(out.first, out.second) != content)
        return std::nullopt;
    return out;
}

QByteArray Archive::wholeContent(const QByteArray &stored, const QVariant &parts)
{
    if (parts.isNull() || !parts.isValid())
        return stored;
    const QByteArray joined = qUncompress(parts.toByteArray());
    if (joined.isEmpty())
        return stored;
    const QList<QByteArray> values = joined.split('\n');
    QByteArray out;
    out.reserve(stored.size() + joined.size());
    qsizetype from = 0;
    qsizetype next = 0;
    for (;;) {
        const auto [at, length] = nextPartKey(stored, from);
        if (at < 0)
            break;
        const qsizetype value = at + length;
        // A placeholder is the number 0 alone: "checks":0 followed by , or }.
        const bool placeholder = value + 1 < stored.size() && stored.at(value) == '0'
            && (stored.at(value + 1) == ',' || stored.at(value + 1) == '}');
        out += QByteArrayView(stored).sliced(from, value - from);
        from = value;
        if (!placeholder)
            continue;
        if (next >= values.size())
            return stored;
        out += values.at(next++);
        from = value + 1;
    }
    if (next != values.size())
        return stored;
    out += QByteArrayView(stored).sliced(from);
    return out;
}

std::optional<ArchiveError> Archive::insertVersion(QVariantList values)
{
    const Dialect &d = m_db->dialect();
    const qint64 id = values.at(0).toLongLong();
    std::optional<std::pair<QByteArray, QByteArray>> split;
    if (d.partsTable) {
        split = splitContent(values.at(16).toString().toUtf8());
        if (split)
            values[16] = QString::fromUtf8(split->first);
    }
    if (auto e = m_db->exec(Stmt::InsertVersion, values))
        return e;
    if (split)
        if (auto e = m_db->exec(Stmt::InsertVersionParts, { id, split->second }))
            return e;
    return m_db->exec(Stmt::InsertVersionGrams, { id });
}

std::optional<ArchiveError> Archive::appendChain(const QString &kind, qint64 refId,
                                                 const QByteArray &entrySha256)
{
    ArchiveResult<std::vector<Row>> last = m_db->rows(Stmt::LastChainEntry);
    if (!last)
        return last.error();
    ArchiveResult<QVariant> highWater = m_db->value(Stmt::ChainHighWater, {}, 0);
    if (!highWater)
        return highWater.error();
    qint64 seq = 1;
    QByteArray prev = genesisHash();
    if (!last->empty()) {
        seq = last->front().at(0).toLongLong() + 1;
        prev = last->front().at(1).toString().toLatin1();
    }
    // Never reuse a number: after a deleted newest entry, the gap stays visible to verify.
    seq = std::max(seq, highWater->toLongLong() + 1);
    return m_db->exec(Stmt::InsertChain,
                      { seq, kind, refId, QString::fromLatin1(entrySha256), QString::fromLatin1(prev),
                        QString::fromLatin1(chainHash(prev, seq, kind, entrySha256)) });
}

std::optional<ArchiveError> Archive::signEntry(const QString &kind, qint64 refId,
                                               const QByteArray &content, const QString &when)
{
    if (!m_key)
        return std::nullopt;
    return m_db->exec(Stmt::InsertSignature,
                      { kind, refId, QString::fromLatin1(m_key->publicKey().toHex()),
                        QString::fromLatin1(m_key->sign(content).toHex()), when });
}

QByteArray Archive::chainHash(const QByteArray &previousHash, qint64 seq, const QString &kind,
                              const QByteArray &entrySha256)
{
    const QByteArray text = "brakelab-archive-chain\n" + previousHash + '\n'
        + QByteArray::number(seq) + '\n' + kind.toLatin1() + '\n' + entrySha256;
    return sha256Hex(text);
}

ArchiveResult<SavedVersion> Archive::add(const NewTest &test, bool allowDuplicate)
{
    return save(test, std::nullopt, QString(), QString(), allowDuplicate);
}

ArchiveResult<qint64> Archive::duplicateOf(const NewTest &test)
{
    const QByteArray want = inputsSha256(test);
    QByteArray firstLog;
    for (const NewFile &f : test.files)
        if (f.role == QLatin1String("log")) {
            firstLog = f.sha256Hex;
            break;
        }
    if (firstLog.isEmpty())
        return qint64(0);
    // Only versions with the same form can hold the same inputs: the index columns are copies of
    // the form's texts, compared before any content is read and parsed.
    const QJsonObject &m = test.meta;
    ArchiveResult<std::vector<Row>> ids = m_db->rows(
        Stmt::VersionsWithFile,
        { str(m, "plate"), str(m, "vin"), str(m, "make_model"), str(m, "operator"),
          str(m, "test_site"), str(m, "station"), str(m, "plate"), QString::fromLatin1(firstLog) });
    if (!ids)
        return ids.error();
    for (const Row &r : *ids) {
        const qint64 id = r.at(0).toLongLong();
        ArchiveResult<QVariant> successor = m_db->value(Stmt::VersionSuccessor, { id });
        if (!successor)
            return successor.error();
        if (successor->isValid() && !successor->isNull())
            continue; // replaced: its current version is checked on its own
        ArchiveResult<std::vector<Row>> voided = m_db->rows(Stmt::VoidOfVersion, { id });
        if (!voided)
            return voided.error();
        if (!voided->empty())
            continue;
        ArchiveResult<std::vector<Row>> v = m_db->rows(Stmt::VersionById, { id });
        if (!v)
            return v.error();
        if (v->empty())
            continue;
        const QJsonObject c = QJsonDocument::fromJson(
            wholeContent(v->front().at(7).toString().toUtf8(), v->front().value(10))).object();
        QByteArrayList logs;
        for (const QJsonValue &f : c.value(QLatin1String("files")).toArray())
            if (f.toObject().value(QLatin1String("role")).toString() == QLatin1String("log"))
                logs << f.toObject().value(QLatin1String("sha256")).toString().toLatin1();
        if (inputsSha256(c.value(QLatin1String("meta")).toObject(),
                         c.value(QLatin1String("settings")).toObject(), logs)
            == want)
            return id;
    }
    return qint64(0);
}

ArchiveResult<std::optional<qint64>> Archive::findDuplicate(const NewTest &test)
{
    std::optional<qint64> out;
    auto e = m_db->read([&]() -> std::optional<ArchiveError> {
        ArchiveResult<qint64> id = duplicateOf(test);
        if (!id)
            return id.error();
        if (*id > 0)
            out = *id;
        return std::nullopt;
    });
    if (e)
        return *e;
    return out;
}

core::RecordAmendment Archive::amendmentOf(const IssuedRecord &replaced, const QString &reason)
{
    core::RecordAmendment a;
    a.replacesNumber = replaced.number;
    a.replacesIssued = replaced.issued;
    a.reason = reason;
    return a;
}

ArchiveResult<std::optional<core::RecordAmendment>>
Archive::recordAmendment(const ArchivedVersion &version)
{
    if (!version.previousId)
        return std::optional<core::RecordAmendment>();
    ArchiveResult<ArchivedVersion> previous = this->version(*version.previousId);
    if (!previous)
        return previous.error();
    ArchiveResult<IssuedRecord> issued = issuedRecord(*previous);
    if (!issued)
        return issued.error();
    const QString reason = version.json.value(QLatin1String("amendment"))
                               .toObject()
                               .value(QLatin1String("reason"))
                               .toString();
    return std::optional<core::RecordAmendment>(amendmentOf(*issued, reason));
}

ArchiveResult<std::optional<core::RecordVoid>> Archive::recordVoid(const ArchivedVersion &version) const
{
    if (!version.voided)
        return std::optional<core::RecordVoid>();
    core::RecordVoid v;
    ArchiveResult<IssuedRecord> issued = issuedRecord(version);
    if (issued) {
        v.recordNumber = issued->number;
        v.recordIssued = issued->issued;
    } else if (issued.error().code == ArchiveErrorCode::NotFound) {
        // Archived without a printed record: the void names the test's save instead.
        v.recordNumber = QStringLiteral("—");
        v.recordIssued = version.created.toUTC();
    } else {
        return issued.error();
    }
    v.voided = version.voided->created.toUTC();
    v.by = version.voided->operatorName;
    v.reason = version.voided->reason;
    return std::optional<core::RecordVoid>(v);
}

ArchiveResult<IssuedRecord> Archive::issuedRecord(const ArchivedVersion &version) const
{
    const StoredFile *file = version.record();
    IssuedRecord r;
    if (file) {
        ArchiveResult<QByteArray> pdf = fileBytes(*file);
        if (!pdf)
            return pdf.error();
        r.json = core::extractRecordJson(*pdf);
        if (auto rec = core::parseRecordJson(r.json)) {
            r.number = rec->printedNumber();
            r.issued = rec->created.toUTC();
            r.language = rec->language;
        } else {
            r.json.clear();
        }
    }
    // The number kept with the version is the one it was saved with.
    if (!version.recordNumber().isEmpty())
        r.number = version.recordNumber();
    if (r.number.isEmpty())
        return err(ArchiveErrorCode::NotFound, MessageCode::ArchiveNoRecord,
            { QString::number(version.id) });
    if (!r.issued.isValid())
        r.issued = version.created.toUTC();
    if (r.language.isEmpty())
        r.language = version.json.value(QLatin1String("record_language")).toString();
    return r;
}

ArchiveResult<SavedVersion> Archive::amend(qint64 id, const NewTest &test, const QString &reason,
                                           const QString &operatorName)
{
    return save(test, id, reason, operatorName);
}

std::optional<ArchiveError> Archive::writeRefusal() const
{
    if (m_access == Access::ReadOnly)
        return err(ArchiveErrorCode::ReadOnly, MessageCode::ArchiveOpenReadOnly,
            { QDir::toNativeSeparators(m_folder) });
    return m_savesRefused;
}

namespace {

    /// What a save knows before its transaction: the new version's uuid and time, its file
    /// list, the summary the archive sorts and filters by, and its amendment (NULL: none).
    struct Saving {
        QString created = nowUtc();
        QString uuid = QUuid::createUuid().toString(QUuid::WithoutBraces);
        QJsonArray files;
        QString verdict;
        int runs = 0;
        QString date;
        QJsonObject summary;
        QJsonValue amendment { QJsonValue::Null };
    };

    /// The save of `test`; an amendment (`amends`) says why and by whom (ISO/IEC 17025 7.5.2).
    Saving savingOf(const NewTest &test, bool amends, const QString &reason,
                    const QString &operatorName)
    {
        Saving s;
        s.files = fileList(test);
        s.verdict = testVerdict(test.analysis);
        s.runs = int(flattenRuns(test.analysis).size());
        s.date = testDate(test.meta, s.created);
        s.summary[QLatin1String("verdict")] = s.verdict;
        s.summary[QLatin1String("runs")] = s.runs;
        s.summary[QLatin1String("test_date")] = s.date;
        if (amends) {
            QJsonObject a;
            a[QLatin1String("reason")] = reason;
            a[QLatin1String("operator")] = operatorName;
            s.amendment = a;
        }
        return s;
    }

    /// Saving the same test twice makes one test: the refusal when `dup` names a test that
    /// holds these logs with this form.
    std::optional<ArchiveError> duplicateRefusal(const ArchiveResult<qint64> &dup)
    {
        if (!dup)
            return dup.error();
        if (*dup <= 0)
            return std::nullopt;
        return ArchiveError { ArchiveErrorCode::Duplicate,
                              QStringLiteral("these logs with this form are already archived as "
                                             "test %1 (amend it, or add --duplicate to keep a "
                                             "second test)")
                                  .arg(*dup),
                              *dup };
    }

    /// In the save's transaction: the new version's lineage, its id `id` the test's id when it
    /// starts a new test, else the version after `replaces`.
    ArchiveResult<Lineage> lineageOf(Db &db, qint64 id, const QString &uuid,
                                     std::optional<qint64> replaces)
    {
        if (replaces)
            return lineageAfter(db, *replaces);
        Lineage lineage; // a new test: its first version
        lineage.testId = id;
        lineage.testUuid = uuid;
        return lineage;
    }

    /// The values of Stmt::InsertVersion: the index columns of the version and its whole
    /// content with its SHA-256.
    QVariantList versionRow(qint64 id, const Saving &s, const Lineage &lineage,
                            const QJsonObject &m, const QByteArray &content, const QByteArray &sha)
    {
        return { id, s.uuid, lineage.testId, lineage.testUuid, lineage.version, lineage.previousId,
                 s.created, s.date, str(m, "plate"), str(m, "vin"), str(m, "make_model"),
                 str(m, "operator"), str(m, "test_site"), str(m, "station"), s.verdict, s.runs,
                 QString::fromUtf8(content), QString::fromLatin1(sha) };
    }

    /// The version's file rows, in the order of its content's list.
    std::optional<ArchiveError> insertFileRows(Db &db, qint64 id, const std::vector<NewFile> &files)
    {
        for (int i = 0; i < int(files.size()); ++i) {
            const NewFile &f = files[std::size_t(i)];
            if (auto e = db.exec(Stmt::InsertVersionFile,
                                 { id, i, f.role, f.name, QString::fromLatin1(f.sha256Hex),
                                   f.sizeBytes }))
                return e;
        }
        return std::nullopt;
    }

} // namespace

ArchiveResult<SavedVersion> Archive::save(const NewTest &test, std::optional<qint64> replaces,
                                          const QString &reason, const QString &operatorName,
                                          bool allowDuplicate)
{
    if (auto refused = writeRefusal())
        return *refused;
    if (auto e = checkFiles(test))
        return *e;
    if (auto e = checkTexts(test.meta, reason, operatorName))
        return *e;
    // The files first, or in the save's transaction, as the backend's store keeps them.
    if (m_files->keepsFiles() == FileStore::When::BeforeTransaction)
        if (auto e = m_files->keep(test))
            return *e;
    const Saving s = savingOf(test, replaces.has_value(), reason, operatorName);
    SavedVersion saved;
    // One transaction: the version, its files, its chain entry and its signature (ISO/IEC 17025
    // 7.5, 7.11.2: records are retained, an amendment is a new version beside the old).
    auto e = m_db->write([&]() -> std::optional<ArchiveError> {
        // The check in the save's transaction: two stations saving at once cannot both pass it.
        if (!replaces && !allowDuplicate)
            if (auto e2 = duplicateRefusal(duplicateOf(test)))
                return e2;
        if (m_files->keepsFiles() == FileStore::When::InTransaction)
            if (auto e2 = m_files->keep(test))
                return e2;
        ArchiveResult<QVariant> next = m_db->value(Stmt::NextVersionId, {}, 1);
        if (!next)
            return next.error();
        const qint64 id = next->toLongLong();
        ArchiveResult<Lineage> lineage = lineageOf(*m_db, id, s.uuid, replaces);
        if (!lineage)
            return lineage.error();
        // Canonical: compact, keys sorted (QJsonObject keeps them sorted); these bytes are kept
        // as they are and hashed as they are.
        const QByteArray content = QJsonDocument(versionContent(test, s.uuid, s.created, *lineage,
            s.files, s.summary, s.amendment)).toJson(QJsonDocument::Compact);
        const QByteArray sha = sha256Hex(content);
        if (auto e2 = insertVersion(versionRow(id, s, *lineage, test.meta, content, sha)))
            return e2;
        if (auto e2 = insertFileRows(*m_db, id, test.files))
            return e2;
        if (auto e2 = appendChain(kKindVersion, id, sha))
            return e2;
        if (auto e2 = signEntry(kKindVersion, id, content, s.created))
            return e2;
        saved = { id, lineage->testId, lineage->version, sha };
        return std::nullopt;
    });
    if (e)
        return replaces ? refused(*e, QStringLiteral("amend tests"),
                                  QStringLiteral("brakelab_supervisor"))
                        : refused(*e, QStringLiteral("save tests"),
                                  QStringLiteral("brakelab_operator or brakelab_supervisor"));
    return saved;
}

ArchiveResult<VoidMark> Archive::voidTest(qint64 id, const QString &reason,
                                          const QString &operatorName)
{
    if (reason.trimmed().isEmpty())
        return err(ArchiveErrorCode::InvalidInput, MessageCode::ArchiveVoidNeedsReason);
    if (auto e = checkTexts({}, reason, operatorName))
        return *e;
    if (auto refused = writeRefusal())
        return *refused;
    VoidMark mark;
    auto e = m_db->write([&]() -> std::optional<ArchiveError> {
        ArchiveResult<std::vector<Row>> row = m_db->rows(Stmt::VersionById, { id });
        if (!row)
            return row.error();
        if (row->empty())
            return err(
                ArchiveErrorCode::NotFound, MessageCode::ArchiveNoTest, { QString::number(id) });
        ArchiveResult<QVariant> successor = m_db->value(Stmt::VersionSuccessor, { id });
        if (!successor)
            return successor.error();
        if (successor->isValid() && !successor->isNull())
            return err(ArchiveErrorCode::Conflict, MessageCode::ArchiveReplacedVoid,
                { QString::number(id), QString::number(successor->toLongLong()) });
        ArchiveResult<std::vector<Row>> voided = m_db->rows(Stmt::VoidOfVersion, { id });
        if (!voided)
            return voided.error();
        if (!voided->empty())
            return err(ArchiveErrorCode::Conflict, MessageCode::ArchiveVoidedOn,
                { QString::number(id), voided->front().at(1).toString(),
                    voided->front().at(2).toString() });
        ArchiveResult<QVariant> next = m_db->value(Stmt::NextVoidId, {}, 1);
        if (!next)
            return next.error();
        const QString created = nowUtc();
        QJsonObject c;
        c[QLatin1String("format")] = kVoidFormat;
        c[QLatin1String("format_version")] = kContentFormatVersion;
        c[QLatin1String("uuid")] = QUuid::createUuid().toString(QUuid::WithoutBraces);
        c[QLatin1String("version_uuid")] = row->front().at(1).toString();
        c[QLatin1String("version_sha256")] = row->front().at(8).toString();
        c[QLatin1String("created_utc")] = created;
        c[QLatin1String("operator")] = operatorName;
        c[QLatin1String("reason")] = reason.trimmed();
        c[QLatin1String("software")] = QStringLiteral("BrakeLab " BRAKELAB_VERSION);
        const QByteArray content = QJsonDocument(c).toJson(QJsonDocument::Compact);
        const QByteArray sha = sha256Hex(content);
        const qint64 voidId = next->toLongLong();
        if (auto e2 = m_db->exec(Stmt::InsertVoid,
                                 { voidId, c.value(QLatin1String("uuid")).toString(), id, created,
                                   operatorName, reason.trimmed(), QString::fromUtf8(content),
                                   QString::fromLatin1(sha) }))
            return e2;
        if (auto e2 = appendChain(kKindVoid, voidId, sha))
            return e2;
        if (auto e2 = signEntry(kKindVoid, voidId, content, created))
            return e2;
        mark.id = voidId;
        mark.created = parseUtc(created);
        mark.operatorName = operatorName;
        mark.reason = reason.trimmed();
        mark.savedBy = isServer() ? m_login : QString();
        return std::nullopt;
    });
    if (e)
        return refused(*e, QStringLiteral("void tests"), QStringLiteral("brakelab_supervisor"));
    return mark;
}

// ---- Reading ---------------------------------------------------------------------------------

namespace {

    /// True when a searched text holds a NUL, which no saved text holds (docs/archive.md,
    /// "Limits"): such a query matches nothing.
    bool holdsNul(const ListQuery &q)
    {
        for (const QString *t : { &q.plate, &q.vin, &q.text, &q.samePlate, &q.sameVin })
            if (t->contains(QChar(u'\0')))
                return true;
        return false;
    }

    /// The length of `t` in code points (an emoji is one), as the trigram index counts it.
    qsizetype characters(const QString &t)
    {
        qsizetype n = 0;
        for (QChar c : t)
            n += c.isLowSurrogate() ? 0 : 1;
        return n;
    }

    /// `t` as one quoted phrase of the search index.
    QString phrase(QString t)
    {
        return u'"' + t.replace(u'"', QStringLiteral("\"\"")) + u'"';
    }

    /// `t` with its ASCII letters in upper case (the case of search_key).
    QString upperAscii(const QString &t)
    {
        QString u = t;
        for (QChar &c : u)
            if (c.unicode() < 128)
                c = c.toUpper();
        return u;
    }

    /// True when the search index finds at most kIndexedSearchCap tests for `query`.
    bool rare(Db &db, const QString &query)
    {
        ArchiveResult<QVariant> n
            = db.value(Stmt::SearchCount, { query, kIndexedSearchCap + 1 }, 0);
        return n && n->toInt() <= kIndexedSearchCap;
    }

    /// The WHERE clause of a list query: the dialect's fixed fragments joined by AND, with their
    /// values bound in order. Every text is a bound value (no user text enters the SQL), and
    /// matched as it is: instr() and strpos() take no wildcards, and the search index is given
    /// one quoted phrase.
    struct ListWhere {
        explicit ListWhere(const ListSql &sql)
            : l(sql)
        {
            add(l.current, {});
        }
        void add(const QString &fragment, const QVariantList &v)
        {
            where << fragment;
            bindFragment(fragment, v, values);
        }
        /// The whole statement, its values ending with the row limit.
        QString sql() const
        {
            return l.select + QStringLiteral(" WHERE ") + where.join(QStringLiteral(" AND "))
                + u' ' + l.order;
        }

        const ListSql &l;
        QStringList where;
        QVariantList values;
    };

    /// The plate as a prefix of the plate key.
    void wherePlate(ListWhere &w, const ListQuery &q)
    {
        if (q.plate.trimmed().isEmpty())
            return;
        const QString low = plateKey(q.plate);
        w.add(w.l.platePrefix, { low, low + QString::fromUcs4(U"\U0010FFFF") });
    }

    /// The VIN as a substring: a substring of 3 characters or more that few tests hold is found
    /// through the trigram index at once; a frequent one (or a shorter one) by the newest-first
    /// scan, which stops at the limit. Counting the matches up to kIndexedSearchCap decides
    /// (docs/archive.md, "Search").
    void whereVin(Db &db, ListWhere &w, const ListQuery &q)
    {
        const QString vin = vinKey(q.vin);
        const QString vinQuery = QStringLiteral("vin : ") + phrase(vin);
        if (characters(vin) >= 3 && rare(db, vinQuery))
            w.add(w.l.vinSearch, { vinQuery });
        else if (!vin.isEmpty())
            w.add(w.l.vinSubstring, { vin });
    }

    /// The free text, as written or as a plate without dots and spaces ("粤B 12345" finds
    /// 粤B·12345): three characters or more through the trigram index when few tests hold it.
    /// One or two characters (the trigram index needs three): the table of every test's
    /// characters and character pairs (schema 6) when few tests hold them, so that a text held
    /// by no test or by few is answered without reading every test; a frequent one by the scan.
    /// All give the tests whose search_key holds the text, or its plate key, as a substring.
    void whereText(Db &db, ListWhere &w, const ListQuery &q)
    {
        const ListSql &l = w.l;
        const QString text = q.text.trimmed();
        const QString key = plateKey(text);
        const QString textQuery = characters(key) >= 3 && key != text
            ? phrase(text) + QStringLiteral(" OR plate_key : ") + phrase(key)
            : phrase(text);
        const bool one = key.isEmpty() || key == upperAscii(text);
        auto rareGram = [&]() {
            const QString second = one ? upperAscii(text) : key;
            ArchiveResult<QVariant> n = db.value(
                Stmt::GramCount, { upperAscii(text), second, kIndexedSearchCap + 1 }, 0);
            return n && n->toInt() <= kIndexedSearchCap;
        };
        const bool shortText = !text.isEmpty() && characters(text) <= 2 && !l.gramOne.isEmpty();
        if (characters(text) >= 3 && rare(db, textQuery))
            w.add(l.textSearch, { textQuery });
        else if (shortText && one && rareGram())
            w.add(l.gramOne, { upperAscii(text) });
        else if (shortText && rareGram())
            w.add(l.gramTwo, { upperAscii(text), key });
        else if (!text.isEmpty() && one)
            w.add(l.textLikeOne, { upperAscii(text) });
        else if (!text.isEmpty())
            w.add(l.textLike, { upperAscii(text), key });
    }

    /// The other tests of the same vehicle (its plate or its VIN), the test dates and the
    /// verdict.
    void whereVehicleDateVerdict(ListWhere &w, const ListQuery &q)
    {
        if (!q.samePlate.isEmpty() || !q.sameVin.isEmpty()) {
            const QString p = plateKey(q.samePlate);
            const QString v = vinKey(q.sameVin);
            w.add(w.l.sameVehicle, { p, p, v, v, q.excludeTestId });
        }
        if (q.from.isValid())
            w.add(w.l.dateFrom, { q.from.toString(Qt::ISODate) });
        if (q.to.isValid())
            w.add(w.l.dateTo, { q.to.addDays(1).toString(Qt::ISODate) });
        if (!q.verdict.isEmpty())
            w.add(w.l.verdict, { q.verdict });
    }

    /// One row of ListSql::select.
    TestSummary summaryOf(const Row &r)
    {
        TestSummary s;
        s.id = r.at(0).toLongLong();
        s.testId = r.at(1).toLongLong();
        s.version = r.at(2).toInt();
        s.plate = r.at(3).toString();
        s.vin = r.at(4).toString();
        s.makeModel = r.at(5).toString();
        s.operatorName = r.at(6).toString();
        s.site = r.at(7).toString();
        s.date = r.at(8).toString();
        s.verdict = r.at(9).toString();
        s.runs = r.at(10).toInt();
        s.created = parseUtc(r.at(11).toString());
        s.voided = r.at(12).toBool();
        s.savedBy = r.value(13).toString();
        s.synced = r.value(14).toBool();
        return s;
    }

    /// The tests `w` selects, in one snapshot.
    ArchiveResult<std::vector<TestSummary>> readSummaries(Db &db, const ListWhere &w)
    {
        const QString sql = w.sql();
        std::vector<TestSummary> out;
        auto e = db.read([&]() -> std::optional<ArchiveError> {
            out.clear();
            ArchiveResult<std::vector<Row>> rows = db.rows(sql, w.values);
            if (!rows)
                return rows.error();
            out.reserve(rows->size());
            for (const Row &r : *rows)
                out.push_back(summaryOf(r));
            return std::nullopt;
        });
        if (e)
            return *e;
        return out;
    }

} // namespace

ArchiveResult<std::vector<TestSummary>> Archive::list(const ListQuery &q)
{
    if (holdsNul(q))
        return std::vector<TestSummary> {};
    ListWhere where(m_db->dialect().list);
    wherePlate(where, q);
    whereVin(*m_db, where, q);
    whereText(*m_db, where, q);
    whereVehicleDateVerdict(where, q);
    where.values.append(std::max(1, q.limit));
    return readSummaries(*m_db, where);
}

ArchiveResult<ArchivedVersion> Archive::readVersion(qint64 id)
{
    ArchiveResult<std::vector<Row>> rows = m_db->rows(Stmt::VersionById, { id });
    if (!rows)
        return rows.error();
    if (rows->empty())
        return err(ArchiveErrorCode::NotFound, MessageCode::ArchiveNoTest, { QString::number(id) });
    const Row &r = rows->front();
    ArchivedVersion v;
    v.id = r.at(0).toLongLong();
    v.uuid = r.at(1).toString();
    v.testId = r.at(2).toLongLong();
    v.testUuid = r.at(3).toString();
    v.version = r.at(4).toInt();
    if (!r.at(5).isNull())
        v.previousId = r.at(5).toLongLong();
    v.created = parseUtc(r.at(6).toString());
    v.content = wholeContent(r.at(7).toString().toUtf8(), r.value(10));
    v.sha256Hex = r.at(8).toString().toLatin1();
    v.savedBy = r.value(9).toString();
    QJsonParseError pe;
    v.json = QJsonDocument::fromJson(v.content, &pe).object();
    if (pe.error != QJsonParseError::NoError)
        return err(ArchiveErrorCode::Corrupt, MessageCode::ArchiveContentNotJson,
            { QString::number(id), pe.errorString() });
    ArchiveResult<std::vector<Row>> files = m_db->rows(Stmt::VersionFiles, { id });
    if (!files)
        return files.error();
    const QJsonArray contentFiles = v.json.value(QLatin1String("files")).toArray();
    for (const Row &f : *files) {
        StoredFile s;
        s.position = f.at(0).toInt();
        s.role = f.at(1).toString();
        s.name = f.at(2).toString();
        s.sha256Hex = f.at(3).toString().toLatin1();
        s.sizeBytes = f.at(4).toLongLong();
        s.format = contentFiles.at(s.position).toObject().value(QLatin1String("format")).toString();
        v.files.push_back(std::move(s));
    }
    ArchiveResult<QVariant> successor = m_db->value(Stmt::VersionSuccessor, { id });
    if (!successor)
        return successor.error();
    if (successor->isValid() && !successor->isNull())
        v.replacedBy = successor->toLongLong();
    ArchiveResult<std::vector<Row>> signature = m_db->rows(Stmt::SignatureOf, { kKindVersion, id });
    if (!signature)
        return signature.error();
    if (!signature->empty()) {
        const Row &sr = signature->front();
        Signature sg;
        sg.publicKey = QByteArray::fromHex(sr.at(0).toString().toLatin1());
        sg.fingerprint = StationKey::fingerprintOf(sg.publicKey);
        sg.signedUtc = sr.at(2).toString();
        sg.valid = StationKey::verify(sg.publicKey, v.content,
                                      QByteArray::fromHex(sr.at(1).toString().toLatin1()));
        v.signature = sg;
    }
    ArchiveResult<std::vector<Row>> voided = m_db->rows(Stmt::VoidOfVersion, { id });
    if (!voided)
        return voided.error();
    if (!voided->empty()) {
        VoidMark m;
        m.id = voided->front().at(0).toLongLong();
        m.created = parseUtc(voided->front().at(1).toString());
        m.operatorName = voided->front().at(2).toString();
        m.reason = voided->front().at(3).toString();
        m.savedBy = voided->front().value(4).toString();
        v.voided = m;
    }
    return v;
}

ArchiveResult<ArchivedVersion> Archive::version(qint64 id)
{
    std::optional<ArchivedVersion> out;
    auto e = m_db->read([&]() -> std::optional<ArchiveError> {
        ArchiveResult<ArchivedVersion> v = readVersion(id);
        if (!v)
            return v.error();
        out = std::move(*v);
        return std::nullopt;
    });
    if (e)
        return *e;
    return std::move(*out);
}

ArchiveResult<std::vector<ArchivedVersion>> Archive::history(qint64 testId)
{
    std::vector<ArchivedVersion> out;
    auto e = m_db->read([&]() -> std::optional<ArchiveError> {
        out.clear();
        ArchiveResult<std::vector<Row>> rows = m_db->rows(Stmt::TestHistory, { testId });
        if (!rows)
            return rows.error();
        for (const Row &r : *rows) {
            ArchiveResult<ArchivedVersion> v = readVersion(r.at(0).toLongLong());
            if (!v)
                return v.error();
            out.push_back(std::move(*v));
        }
        return std::nullopt;
    });
    if (e)
        return *e;
    return out;
}

ArchiveResult<QByteArray> Archive::fileBytes(const StoredFile &file) const
{
    return m_files->bytes(file);
}

ArchiveResult<QStringList> Archive::exportVersion(const ArchivedVersion &v, const QString &folder) const
{
    if (!QDir().mkpath(folder))
        return err(ArchiveErrorCode::Io, MessageCode::ArchiveNotCreated,
            { QDir::toNativeSeparators(folder) });
    auto write = [&](const QString &name, const QByteArray &bytes) -> std::optional<ArchiveError> {
        QSaveFile f(QDir(folder).filePath(name));
        if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit())
            return err(ArchiveErrorCode::Io, MessageCode::ArchiveFileNotWritten,
                { QDir::toNativeSeparators(f.fileName()), f.errorString() });
        return std::nullopt;
    };
    QStringList written;
    QSet<QString> used { QStringLiteral("results.json") };
    for (const StoredFile &f : v.files) {
        ArchiveResult<QByteArray> bytes = fileBytes(f);
        if (!bytes)
            return bytes.error();
        QString name = f.role == QLatin1String("record") ? QStringLiteral("record.pdf")
                                                         : QFileInfo(f.name).fileName();
        if (name.isEmpty() || name == QLatin1String(".") || name == QLatin1String(".."))
            name = QStringLiteral("log");
        // Two logs of one name (from two folders): the second gets a number.
        const QString base = QFileInfo(name).completeBaseName();
        const QString suffix = QFileInfo(name).suffix();
        for (int n = 2; used.contains(name); ++n)
            name = QStringLiteral("%1-%2%3").arg(base).arg(n).arg(suffix.isEmpty() ? QString()
                                                                                    : u'.' + suffix);
        used.insert(name);
        if (auto e = write(name, *bytes))
            return *e;
        written << name;
    }
    if (auto e = write(QStringLiteral("results.json"),
                       QJsonDocument(versionToJson(v)).toJson(QJsonDocument::Indented)))
        return *e;
    written << QStringLiteral("results.json");
    return written;
}

} // namespace brakelab::archive
