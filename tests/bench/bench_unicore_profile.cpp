// SPDX-License-Identifier: GPL-3.0-or-later
// Decode speed of the Unicore binary decoder and of a receiver profile's sentences next to the
// NMEA decoder's, in the same run: one simulated 10-minute 100 Hz session written as NMEA +
// #MARK1TIMEA, as Unicore binary (BESTNAVB + UNIHEADINGB), and as NMEA whose pedal events are a
// brake box's $PXYZ,EVT sentence read through a profile; each decoded on one thread from memory,
// best of three (MB/s and epochs/s).
//   build/bench/bench_unicore_profile
#include "core/formats/log_reader.h"
#include "core/formats/receiver_profile.h"
#include "core/formats/stream_decoder.h"
#include "core/sim/braking_simulator.h"
#include "core/sim/sim_writers.h"

#include <QCoreApplication>
#include <QElapsedTimer>

#include <cmath>
#include <cstdio>

using namespace brakelab::core;

namespace {

void measure(const char *name, const QByteArray &bytes, formats::LogFormat format,
    std::shared_ptr<const formats::ReceiverProfile> profile = nullptr)
{
    double best = 1e30;
    std::size_t epochs = 0, events = 0;
    for (int k = 0; k < 3; ++k) {
        formats::DecoderOptions o;
        o.receiverProfile = profile;
        QElapsedTimer t;
        t.start();
        std::unique_ptr<formats::Decoder> d = formats::makeDecoder(format, o);
        d->feed(bytes);
        const Result<RecordedRun> run = d->finish();
        const double s = double(t.nsecsElapsed()) * 1e-9;
        if (!run) {
            std::printf("%s: %s\n", name, qPrintable(run.error().toString()));
            return;
        }
        best = std::min(best, s);
        epochs = run->epochs.size();
        events = run->pedalEvents.size();
    }
    std::printf("%-34s %8.1f MB %8.3f s %7.0f MB/s %9.0f epochs/s (%zu epochs, %zu events)\n", name,
        double(bytes.size()) / 1e6, best, double(bytes.size()) / 1e6 / best, double(epochs) / best,
        epochs, events);
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    sim::SimConfig cfg;
    cfg.rateHz = 100;
    cfg.runs = 80;
    cfg.seed = 2118;
    const sim::SimulatedSession s = sim::simulate(cfg);
    const QByteArray nmea = sim::writeNmea(s.run);
    const QByteArray unicore = sim::writeUnicore(s.run);
    QByteArray vendor;
    vendor.reserve(nmea.size());
    for (const QByteArray &line : nmea.split('\n')) {
        if (line.isEmpty())
            continue;
        if (!line.startsWith("#MARK1TIMEA")) {
            vendor += line + '\n';
            continue;
        }
        const double sow = line.mid(line.indexOf(';') + 1).split(',').at(1).toDouble();
        const double tod = std::fmod(sow - 18.0, 86400.0);
        const int hh = int(tod / 3600), mm = int((tod - hh * 3600) / 60);
        vendor += sim::nmeaSentence("PXYZ,EVT," + QByteArray::number(hh).rightJustified(2, '0')
            + QByteArray::number(mm).rightJustified(2, '0')
            + QByteArray::number(tod - hh * 3600 - mm * 60, 'f', 7).rightJustified(10, '0'));
    }
    const auto profile = formats::parseReceiverProfile(
        R"({"name": "XYZ", "sentences": [{"tag": "$PXYZ,EVT", "time": {"field": 2, "format": "hhmmss"}}]})");
    auto shared = std::make_shared<formats::ReceiverProfile>(*profile);
    measure("NMEA + #MARK1TIMEA (nmea)", nmea, formats::LogFormat::Nmea);
    measure("NMEA + #MARK1TIMEA (mixed)", nmea, formats::LogFormat::Mixed);
    measure("Unicore binary (unicore)", unicore, formats::LogFormat::Unicore);
    measure("Unicore binary (mixed)", unicore, formats::LogFormat::Mixed);
    measure("NMEA + $PXYZ,EVT profile (mixed)", vendor, formats::LogFormat::Mixed, shared);
    return 0;
}
