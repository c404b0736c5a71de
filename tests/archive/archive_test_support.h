// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Helpers of the archive tests (header only): sessions made from the core's simulator, as the
// desktop application and brakelab-cli build them from real logs.

#include "core/archive/archive.h"
#include "core/formats/csv_run.h"
#include "core/formats/log_reader.h"
#include "core/report/session.h"
#include "core/sim/braking_simulator.h"

#include <QDir>
#include <QFile>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QString>

namespace brakelab::test {

/// A simulated log: `runs` braking runs at `rateHz`, as the BrakeLab run CSV.
inline QByteArray simulatedCsv(int runs, quint64 seed, double rateHz = 20, double decel = 7.5)
{
    core::sim::SimConfig cfg;
    cfg.rateHz = rateHz;
    cfg.runs = runs;
    cfg.seed = seed;
    cfg.fullDecelMps2 = decel;
    return core::formats::writeRunCsv(core::sim::simulate(cfg).run, true);
}

/// A session of one or more logs (bytes kept, as the archive needs them), evaluated.
inline core::Session sessionOf(const std::vector<std::pair<QString, QByteArray>> &logs,
                               const core::InspectionForm &form)
{
    core::Session s;
    s.form = form;
    for (const auto &[name, bytes] : logs) {
        core::Result<core::RecordedRun> r
            = core::formats::readLogData(bytes, name, s.readOptions(core::formats::LogFormat::Auto));
        if (!r)
            qFatal("simulated log does not decode: %s", qPrintable(r.error().toString()));
        core::SessionSource src;
        src.path = QStringLiteral("/data/") + name;
        src.sha256Hex = core::sha256Hex(bytes);
        src.sizeBytes = bytes.size();
        src.rawData = bytes;
        src.log = std::move(*r);
        s.addSource(std::move(src));
    }
    s.evaluate();
    return s;
}

inline core::InspectionForm formFor(const QString &plate, const QString &vin,
                                    const QString &operatorName, const QDateTime &time,
                                    const QString &makeModel = QStringLiteral("Demo sedan"),
                                    const QString &site = QStringLiteral("Lane 2"))
{
    core::InspectionForm f;
    f.plate = plate;
    f.vin = vin;
    f.makeModel = makeModel;
    f.operatorName = operatorName;
    f.testTime = time;
    f.testSite = site;
    f.presetId = QStringLiteral("passenger-unladen");
    f.vehicleLengthM = 4.6;
    f.vehicleWidthM = 1.8;
    return f;
}

/// Runs SQL on the archive's database from a connection of the test's own (a tamperer's tool).
inline QString tamper(const QString &archiveFolder, const QStringList &statements)
{
    const QString name = QStringLiteral("tamper-%1").arg(quintptr(&statements));
    QString error;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
        db.setDatabaseName(archiveFolder + QStringLiteral("/archive.sqlite"));
        if (!db.open())
            error = db.lastError().text();
        for (const QString &sql : statements) {
            if (!error.isEmpty())
                break;
            QSqlQuery q(db);
            if (!q.exec(sql))
                error = sql + QStringLiteral(": ") + q.lastError().text();
        }
        db.close();
    }
    QSqlDatabase::removeDatabase(name);
    return error;
}

/// Loads an SQL dump (sqlite3 .dump) into a new database file: statements end with ';' at the
/// end of a line, outside quotes.
inline QString loadDump(const QString &dumpPath, const QString &databaseFile)
{
    QFile f(dumpPath);
    if (!f.open(QIODevice::ReadOnly))
        return QStringLiteral("cannot read ") + dumpPath;
    const QString text = QString::fromUtf8(f.readAll());
    QStringList statements;
    QString current;
    bool quoted = false;
    for (qsizetype i = 0; i < text.size(); ++i) {
        const QChar c = text.at(i);
        current.append(c);
        if (c == u'\'')
            quoted = !quoted;
        if (!quoted && c == u';' && (i + 1 == text.size() || text.at(i + 1) == u'\n')) {
            statements << current.trimmed();
            current.clear();
        }
    }
    const QString name = QStringLiteral("dump-%1").arg(quintptr(&statements));
    QString error;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
        db.setDatabaseName(databaseFile);
        if (!db.open())
            error = db.lastError().text();
        for (const QString &sql : statements) {
            if (!error.isEmpty())
                break;
            QSqlQuery q(db);
            if (!q.exec(sql))
                error = sql.left(80) + QStringLiteral(": ") + q.lastError().text();
        }
        // As the archive was on disk: WAL journal (a dump does not carry it).
        QSqlQuery q(db);
        if (error.isEmpty() && !q.exec(QStringLiteral("PRAGMA journal_mode = WAL")))
            error = q.lastError().text();
        q.finish();
        db.close();
    }
    QSqlDatabase::removeDatabase(name);
    return error;
}

/// Copies a folder tree.
inline bool copyTree(const QString &from, const QString &to)
{
    QDir src(from);
    if (!QDir().mkpath(to))
        return false;
    for (const QFileInfo &fi : src.entryInfoList(QDir::Files | QDir::Dirs | QDir::NoDotAndDotDot)) {
        const QString target = QDir(to).filePath(fi.fileName());
        if (fi.isDir() ? !copyTree(fi.filePath(), target) : !QFile::copy(fi.filePath(), target))
            return false;
    }
    return true;
}

} // namespace brakelab::test
