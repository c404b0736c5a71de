// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/archive/tls_probe.h"

#include <QFile>

#ifdef Q_OS_UNIX
#include <netdb.h>
#include <openssl/ssl.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>
#endif

#include <cstring>

namespace brakelab::archive {

#ifdef Q_OS_UNIX
namespace {

    /// A TCP connection to the server with a few seconds' time-outs; -1 when none.
    int connectTo(const QString &host, int port)
    {
        addrinfo hints {};
        hints.ai_family = AF_UNSPEC;
        hints.ai_socktype = SOCK_STREAM;
        addrinfo *found = nullptr;
        if (::getaddrinfo(
                host.toUtf8().constData(), QByteArray::number(port).constData(), &hints, &found)
            != 0)
            return -1;
        int fd = -1;
        for (addrinfo *a = found; a && fd < 0; a = a->ai_next) {
            fd = ::socket(a->ai_family, a->ai_socktype, a->ai_protocol);
            if (fd < 0)
                continue;
            timeval t { 5, 0 };
            ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &t, sizeof t);
            ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &t, sizeof t);
            if (::connect(fd, a->ai_addr, a->ai_addrlen) != 0) {
                ::close(fd);
                fd = -1;
            }
        }
        ::freeaddrinfo(found);
        return fd;
    }

} // namespace
#endif

std::optional<bool> serverCertificateOutOfDate(const ServerAddress &address)
{
#ifdef Q_OS_UNIX
    const QString root = address.parameter(QStringLiteral("sslrootcert"));
    if (root.isEmpty() || address.host.startsWith(u'/'))
        return std::nullopt;
    const int fd = connectTo(address.host, address.port);
    if (fd < 0)
        return std::nullopt;
    std::optional<bool> verdict;
    // PostgreSQL's SSLRequest (protocol 3, "Message Formats"): length 8, code 80877103; the
    // server answers 'S' and the TLS handshake follows.
    const unsigned char request[8] = { 0, 0, 0, 8, 0x04, 0xd2, 0x16, 0x2f };
    char answer = 0;
    if (::send(fd, request, sizeof request, MSG_NOSIGNAL) == ssize_t(sizeof request)
        && ::recv(fd, &answer, 1, 0) == 1 && answer == 'S') {
        SSL_CTX *ctx = SSL_CTX_new(TLS_client_method());
        if (ctx
            && SSL_CTX_load_verify_locations(ctx, QFile::encodeName(root).constData(), nullptr)
                == 1) {
            // Not verified here on purpose: the handshake completes and OpenSSL's verdict is read.
            SSL_CTX_set_verify(ctx, SSL_VERIFY_NONE, nullptr);
            if (SSL *ssl = SSL_new(ctx)) {
                SSL_set_fd(ssl, fd);
                SSL_set_tlsext_host_name(ssl, address.host.toUtf8().constData());
                if (SSL_connect(ssl) == 1) {
                    const long r = SSL_get_verify_result(ssl);
                    verdict = false;
                    // Out of date, and only that: the same chain verifies when the dates are
                    // not checked (a certificate of another CA that is also expired is named
                    // as of another CA).
                    if (r == X509_V_ERR_CERT_HAS_EXPIRED || r == X509_V_ERR_CERT_NOT_YET_VALID) {
#if OPENSSL_VERSION_NUMBER >= 0x30000000L
                        X509 *peer = SSL_get1_peer_certificate(ssl);
#else
                        X509 *peer = SSL_get_peer_certificate(ssl);
#endif
                        X509_STORE_CTX *check = X509_STORE_CTX_new();
                        if (peer && check
                            && X509_STORE_CTX_init(check, SSL_CTX_get_cert_store(ctx), peer,
                                   SSL_get_peer_cert_chain(ssl))
                                == 1) {
                            X509_STORE_CTX_set_flags(check, X509_V_FLAG_NO_CHECK_TIME);
                            verdict = X509_verify_cert(check) == 1;
                        }
                        X509_STORE_CTX_free(check);
                        X509_free(peer);
                    }
                }
                SSL_free(ssl);
            }
        }
        SSL_CTX_free(ctx);
    }
    ::close(fd);
    return verdict;
#else
    Q_UNUSED(address);
    return std::nullopt;
#endif
}

} // namespace brakelab::archive
