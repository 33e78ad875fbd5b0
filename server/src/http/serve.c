/* `aerod serve`: starts libmicrohttpd with the configured limits, waits for
 * SIGTERM/SIGINT, then drains in-flight requests and stops; SIGHUP is
 * logged and ignored. */
#define _POSIX_C_SOURCE 200809L
#include "http/serve.h"

#include <arpa/inet.h>
#include <errno.h>
#include <malloc.h>
#include <pthread.h>
#include <signal.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <sys/socket.h>
#include <unistd.h>
#include <microhttpd.h>
#include "http/http_config.h"
#include "http/http_handler.h"
#include "http/http_log.h"
#include "http/http_metrics.h"

typedef union {
    struct sockaddr sa;
    struct sockaddr_in in4;
    struct sockaddr_in6 in6;
} address;

/* MHD 0.9.75 closes a connection over --connection-limit or --per-ip-limit
 * as it accepts it, with this log line and no callback: the line is the
 * one sign of it, so it is counted here, and printed unless --quiet. */
static const char refused_line[] = "Server reached connection limit";

static void on_mhd_log(void *cls, const char *fmt, va_list ap)
    __attribute__((format(printf, 2, 0)));

static void on_mhd_log(void *cls, const char *fmt, va_list ap)
{
    const aerod_http_server *srv = cls;
    if (strncmp(fmt, refused_line, sizeof refused_line - 1) == 0)
        aerod_http_metrics_refused(srv->metrics);
    if (!srv->cfg->quiet)
        aerod_http_log_mhd(NULL, fmt, ap);
}

static struct MHD_Daemon *start(aerod_http_server *srv, const aerod_http_config *cfg, address *addr)
{
    unsigned int flags = (unsigned int)MHD_USE_EPOLL_INTERNAL_THREAD | (unsigned int)MHD_USE_ITC |
                         (unsigned int)MHD_USE_ERROR_LOG;
    memset(addr, 0, sizeof *addr);
    if (cfg->family == AF_INET6) {
        addr->in6.sin6_family = AF_INET6;
        addr->in6.sin6_addr = cfg->addr6;
        addr->in6.sin6_port = htons((uint16_t)cfg->port);
        flags |= (unsigned int)MHD_USE_IPv6;
    } else {
        addr->in4.sin_family = AF_INET;
        addr->in4.sin_addr = cfg->addr4;
        addr->in4.sin_port = htons((uint16_t)cfg->port);
    }
    /* MHD's defaults are unsafe here: no timeout, no per-IP limit. */
    return MHD_start_daemon(
        flags, (uint16_t)cfg->port, NULL, NULL, aerod_http_on_request, srv,
        MHD_OPTION_EXTERNAL_LOGGER, on_mhd_log, srv, /* first, or MHD complains */
        MHD_OPTION_SOCK_ADDR, &addr->sa, MHD_OPTION_THREAD_POOL_SIZE, (unsigned int)cfg->threads,
        MHD_OPTION_CONNECTION_TIMEOUT, (unsigned int)cfg->connection_timeout,
        MHD_OPTION_CONNECTION_LIMIT, (unsigned int)cfg->connection_limit,
        MHD_OPTION_PER_IP_CONNECTION_LIMIT, (unsigned int)cfg->per_ip_limit,
        MHD_OPTION_CONNECTION_MEMORY_LIMIT, cfg->connection_memory, MHD_OPTION_NOTIFY_COMPLETED,
        aerod_http_on_completed, srv, MHD_OPTION_NOTIFY_CONNECTION, aerod_http_guard_notify,
        srv->guard, MHD_OPTION_END);
}

static void print_address(const aerod_http_config *cfg, const char *what, unsigned port)
{
    char text[INET6_ADDRSTRLEN];
    bool v6 = cfg->family == AF_INET6;
    inet_ntop(cfg->family, v6 ? (const void *)&cfg->addr6 : (const void *)&cfg->addr4, text,
              sizeof text);
    aerod_http_log_line("aerod: %s %s%s%s:%u", what, v6 ? "[" : "", text, v6 ? "]" : "", port);
}

/* Waits until no request is in flight, for at most timeout_s seconds; a
 * second signal cuts the wait short. Returns the requests still in flight. */
static size_t drain(aerod_http_server *srv, const sigset_t *stop, size_t timeout_s)
{
    struct timespec now, deadline;
    clock_gettime(CLOCK_MONOTONIC, &deadline);
    deadline.tv_sec += (time_t)timeout_s;
    const struct timespec tick = {0, 10 * 1000 * 1000};
    size_t left;
    while ((left = atomic_load(&srv->in_flight)) > 0) {
        clock_gettime(CLOCK_MONOTONIC, &now);
        if (now.tv_sec > deadline.tv_sec ||
            (now.tv_sec == deadline.tv_sec && now.tv_nsec >= deadline.tv_nsec))
            break;
        if (sigtimedwait(stop, NULL, &tick) > 0)
            break;
    }
    return left;
}

/* A request takes about 200 kB of heap and gives it all back. Above glibc's
 * default trim threshold (128 kB) of free memory at the top of a thread's
 * heap, free() returns it to the kernel, so nearly every request shrank
 * its worker's heap and the next grew it and faulted the pages in again
 * (sysmalloc and page faults were the daemon's largest costs under load).
 * A threshold of 1 MB keeps a request's worth per worker thread. */
#define HEAP_KEPT_BYTES (1 << 20)

static void keep_heap_between_requests(void)
{
#ifdef M_TRIM_THRESHOLD
    mallopt(M_TRIM_THRESHOLD, HEAP_KEPT_BYTES);
#endif
}

int aerod_serve_main(int argc, char **argv)
{
    aerod_http_config cfg;
    switch (aerod_http_config_load(&cfg, argc, argv, stdout, stderr)) {
    case AEROD_HTTP_CONFIG_OK: break;
    case AEROD_HTTP_CONFIG_HELP: return 0;
    case AEROD_HTTP_CONFIG_ERROR: return 2;
    }

    /* Blocked before MHD starts its threads, so only sigwait sees them.
     * SIGHUP (a closed terminal, or a log rotator's "reopen") is waited
     * for too, and ignored: the log is stderr, which aerod does not own. */
    sigset_t stop, waited;
    sigemptyset(&stop);
    sigaddset(&stop, SIGTERM);
    sigaddset(&stop, SIGINT);
    waited = stop;
    sigaddset(&waited, SIGHUP);
    int err = pthread_sigmask(SIG_BLOCK, &waited, NULL);
    if (err != 0) {
        fprintf(stderr, "aerod serve: cannot block signals: %s\n", strerror(err));
        return 1;
    }
    signal(SIGPIPE, SIG_IGN); /* a closed stderr pipe must not kill the daemon */
    keep_heap_between_requests();

    aerod_http_guard guard;
    if (!aerod_http_guard_start(&guard, cfg.connection_limit, cfg.header_timeout,
                                cfg.body_timeout)) {
        fprintf(stderr, "aerod serve: cannot start the connection guard\n");
        return 1;
    }
    aerod_http_metrics metrics;
    aerod_http_metrics_init(&metrics);
    aerod_http_server srv = {.cfg = &cfg, .guard = &guard, .metrics = &metrics};
    atomic_init(&srv.in_flight, 0);
    atomic_init(&srv.stopping, false);
    address addr;
    errno = 0;
    struct MHD_Daemon *d = start(&srv, &cfg, &addr);
    if (d == NULL) {
        int e = errno;
        aerod_http_guard_stop(&guard);
        print_address(&cfg, "cannot listen on", (unsigned)cfg.port);
        if (e != 0)
            fprintf(stderr, "aerod serve: %s\n", strerror(e));
        return 1;
    }
    const union MHD_DaemonInfo *info = MHD_get_daemon_info(d, MHD_DAEMON_INFO_BIND_PORT);
    print_address(&cfg, "listening on", info != NULL ? info->port : (unsigned)cfg.port);

    int sig = 0;
    while (sigwait(&waited, &sig) != 0 || sig == SIGHUP)
        if (sig == SIGHUP && !cfg.quiet)
            aerod_http_log_line("aerod: SIGHUP ignored (the log is stderr; SIGTERM stops)");
    atomic_store(&srv.stopping, true);
    /* With a thread pool the quiesced socket must stay open until
     * MHD_stop_daemon (the MHD manual); shutting it down now makes the
     * kernel refuse new connections meanwhile. */
    MHD_socket listener = MHD_quiesce_daemon(d);
    if (listener != MHD_INVALID_SOCKET)
        shutdown(listener, SHUT_RDWR);
    if (!cfg.quiet)
        aerod_http_log_line("aerod: %s: draining %zu requests",
                            sig == SIGINT ? "SIGINT" : "SIGTERM", atomic_load(&srv.in_flight));
    size_t left = drain(&srv, &stop, cfg.connection_timeout);
    if (left > 0)
        aerod_http_log_line("aerod: stopping with %zu requests unfinished", left);
    MHD_stop_daemon(d);
    aerod_http_guard_stop(&guard);
    if (listener != MHD_INVALID_SOCKET)
        close(listener);
    if (!cfg.quiet)
        aerod_http_log_line("aerod: stopped");
    return 0;
}
