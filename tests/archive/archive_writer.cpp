// SPDX-License-Identifier: GPL-3.0-or-later
// A helper of tst_archive_processes (not a test): a second program that writes into an archive,
// as the desktop application and brakelab-cli do, so that the test can kill it mid-save, run two
// at once, or run it on a small or read-only file system of its own.
//
//   archive_writer save-loop FOLDER N TAG   save N small tests; prints "ready", then
//                                           "begin I" before and "saved ID" after each save
//   archive_writer disk FOLDER              (in a mount namespace) mount a 1 MB tmpfs on FOLDER,
//                                           save until the disk is full, remount it read-only;
//                                           prints one JSON object of what happened
#include "archive_test_support.h"

#include "core/archive/archive.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>
#include <sys/mount.h>

using namespace brakelab;
using namespace brakelab::archive;

namespace {

void say(const QByteArray &line)
{
    std::fwrite(line.constData(), 1, std::size_t(line.size()), stdout);
    std::fputc('\n', stdout);
    std::fflush(stdout);
}

/// A small real test: a simulated run of its own (1 run, 20 Hz, about 15 kB), evaluated.
NewTest smallTest(const QString &tag, int i)
{
    const quint64 seed = qHash(tag) * 1000003u + quint64(i);
    const QByteArray log = test::simulatedCsv(1, seed);
    const QString plate = QStringLiteral("W%1-%2").arg(tag).arg(i, 4, 10, QLatin1Char('0'));
    const core::Session s = test::sessionOf(
        { { QStringLiteral("run-%1-%2.csv").arg(tag).arg(i), log } },
        test::formFor(plate, QStringLiteral("LTEST%1%2").arg(tag).arg(i, 8, 10, QLatin1Char('0')),
                      QStringLiteral("Writer %1").arg(tag),
                      QDateTime(QDate(2025, 6, 1), QTime(8, 0)).addSecs(60 * i)));
    return newTestFromSession(s, {}, QByteArray("%PDF-1.4 record ") + plate.toUtf8()
                                         + QByteArray(2000, ' '),
                              QStringLiteral("en"));
}

int saveLoop(const QString &folder, int n, const QString &tag)
{
    auto a = Archive::open(folder);
    if (!a) {
        say("error " + archiveErrorKey(a.error().code).toUtf8() + ' ' + a.error().detail.toUtf8());
        return 3;
    }
    say("ready");
    for (int i = 1; i <= n; ++i) {
        const NewTest t = smallTest(tag, i);
        say("begin " + QByteArray::number(i));
        auto s = (*a)->add(t);
        if (!s) {
            say("error " + archiveErrorKey(s.error().code).toUtf8() + ' ' + s.error().detail.toUtf8());
            return 3;
        }
        say("saved " + QByteArray::number(s->id));
    }
    return 0;
}

QJsonObject errorJson(const ArchiveError &e)
{
    QJsonObject o;
    o[QLatin1String("code")] = archiveErrorKey(e.code);
    o[QLatin1String("detail")] = e.detail;
    return o;
}

int disk(const QString &folder)
{
    QJsonObject out;
    if (::mount("tmpfs", QFile::encodeName(folder).constData(), "tmpfs", 0, "size=1m") != 0) {
        out[QLatin1String("skip")] = QStringLiteral("cannot mount a tmpfs: %1")
                                         .arg(QString::fromLocal8Bit(std::strerror(errno)));
        say(QJsonDocument(out).toJson(QJsonDocument::Compact));
        return 0;
    }
    const QString archiveFolder = folder + QStringLiteral("/archive");
    int saved = 0;
    std::optional<ArchiveError> full;
    {
        auto a = Archive::open(archiveFolder);
        if (!a) {
            out[QLatin1String("open")] = errorJson(a.error());
            say(QJsonDocument(out).toJson(QJsonDocument::Compact));
            return 0;
        }
        for (int i = 1; i <= 400 && !full; ++i) {
            auto s = (*a)->add(smallTest(QStringLiteral("D"), i));
            if (s)
                ++saved;
            else
                full = s.error();
        }
        out[QLatin1String("saved")] = saved;
        if (full)
            out[QLatin1String("full")] = errorJson(*full);
        // Once more, on the same full disk.
        auto again = (*a)->add(smallTest(QStringLiteral("D"), 999));
        out[QLatin1String("again")] = again ? QJsonValue(QStringLiteral("saved")) : QJsonValue(errorJson(again.error()));
        if (again)
            ++saved;
        const VerifyReport r = (*a)->verify();
        out[QLatin1String("intact_after_full")] = r.intact();
        out[QLatin1String("versions_after_full")] = r.versions;
        QJsonArray problems;
        for (const VerifyProblem &p : r.problems)
            problems.append(p.kind + QStringLiteral(": ") + p.detail);
        out[QLatin1String("problems")] = problems;
        out[QLatin1String("saved")] = saved;
    }
    // The same archive on a read-only file system.
    if (::mount(nullptr, QFile::encodeName(folder).constData(), nullptr, MS_REMOUNT | MS_RDONLY,
                nullptr)
        != 0) {
        out[QLatin1String("readonly_skip")] = QString::fromLocal8Bit(std::strerror(errno));
        say(QJsonDocument(out).toJson(QJsonDocument::Compact));
        return 0;
    }
    auto w = Archive::open(archiveFolder, Archive::Access::ReadWrite);
    out[QLatin1String("readonly_write_open")] = w ? QJsonValue(QStringLiteral("opened")) : QJsonValue(errorJson(w.error()));
    auto ro = Archive::openExisting(archiveFolder);
    if (!ro) {
        out[QLatin1String("readonly_read_open")] = errorJson(ro.error());
    } else {
        out[QLatin1String("readonly_access")] = (*ro)->access() == Archive::Access::ReadOnly
            ? QStringLiteral("read-only") : QStringLiteral("read-write");
        auto l = (*ro)->list({});
        out[QLatin1String("readonly_listed")] = l ? int(l->size()) : -1;
        auto s = (*ro)->add(smallTest(QStringLiteral("R"), 1));
        out[QLatin1String("readonly_save")] = s ? QJsonValue(QStringLiteral("saved")) : QJsonValue(errorJson(s.error()));
        auto v = (*ro)->voidTest(1, QStringLiteral("x"), QStringLiteral("y"));
        out[QLatin1String("readonly_void")] = v ? QJsonValue(QStringLiteral("voided")) : QJsonValue(errorJson(v.error()));
        out[QLatin1String("readonly_intact")] = (*ro)->verify().intact();
    }
    say(QJsonDocument(out).toJson(QJsonDocument::Compact));
    return 0;
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    const QStringList args = app.arguments();
    if (args.size() == 5 && args.at(1) == QLatin1String("save-loop"))
        return saveLoop(args.at(2), args.at(3).toInt(), args.at(4));
    if (args.size() == 3 && args.at(1) == QLatin1String("disk"))
        return disk(args.at(2));
    std::fputs("usage: archive_writer save-loop FOLDER N TAG | disk FOLDER\n", stderr);
    return 2;
}
