//! A UDP relay that injects network faults: datagrams from a client to
//! `--listen` go on to a server at `--to`, the server's datagrams back to
//! the client, and on the way each direction loses, duplicates, reorders
//! and delays datagrams with the given probabilities. It stands in for a
//! kernel's network emulator where there is none: it knows no protocol.
//!
//! Each direction draws from its own seeded stream (ChaCha8, the seed,
//! stream 0 towards the server and 1 towards the client), three numbers
//! per datagram whatever happens to it, and one delay per copy sent: for a
//! seed, the faults depend only on the order in which datagrams arrive.
//! Per datagram: lost with probability `loss`; otherwise, if none is held
//! back, held back with probability `reorder` and released right after the
//! next datagram that goes on; otherwise sent twice with probability
//! `duplicate`. Every copy sent waits a delay drawn uniformly from
//! `jitter` (so that later datagrams may overtake it). The relay serves one
//! client at a time (the last one heard from) and stops by itself after
//! `idle_exit` without a datagram.

use crate::Error;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::fmt;
use std::net::{SocketAddr, UdpSocket};
use std::time::{Duration, Instant};

#[derive(Clone, Debug)]
pub struct RelayOptions {
    /// Probabilities in [0, 1], the same for both directions.
    pub loss: f64,
    pub duplicate: f64,
    pub reorder: f64,
    /// Each copy is delayed by a time drawn uniformly from this range.
    pub jitter: (Duration, Duration),
    pub seed: u64,
    /// Exit after this long without a datagram in either direction.
    pub idle_exit: Duration,
}

impl RelayOptions {
    /// Every option in its range, or why not.
    pub fn check(&self) -> Result<(), Error> {
        for (name, p) in [("loss", self.loss), ("duplicate", self.duplicate), ("reorder", self.reorder)] {
            if !(0.0..=1.0).contains(&p) {
                return Err(Error::Invalid(format!("{name} = {p} is no probability in [0, 1]")));
            }
        }
        if self.jitter.0 > self.jitter.1 {
            return Err(Error::Invalid(format!("jitter {:?}..{:?}: the minimum is above the maximum", self.jitter.0, self.jitter.1)));
        }
        if self.jitter.1 > Duration::from_secs(10) {
            return Err(Error::Invalid(format!("jitter up to {:?}: at most 10 s", self.jitter.1)));
        }
        if self.idle_exit.is_zero() {
            return Err(Error::Invalid("idle_exit must be above 0".into()));
        }
        Ok(())
    }
}

/// What happened in one direction.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Counts {
    /// Datagrams that arrived.
    pub received: u64,
    /// Copies sent on (duplicates and released ones included).
    pub sent: u64,
    pub lost: u64,
    pub duplicated: u64,
    pub reordered: u64,
    /// Held back or delayed when the relay stopped, never sent.
    pub unsent: u64,
}

impl fmt::Display for Counts {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "received {} sent {} lost {} duplicated {} reordered {} unsent {}",
            self.received, self.sent, self.lost, self.duplicated, self.reordered, self.unsent
        )
    }
}

/// Both directions.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RelayCounts {
    /// From the client to the server.
    pub to_server: Counts,
    /// From the server back to the client.
    pub to_client: Counts,
}

/// One direction: its faults, its delayed copies and its held datagram.
struct Pump<'a> {
    rng: ChaCha8Rng,
    options: &'a RelayOptions,
    /// (due, datagram), in the order of `due` (equal ones in arrival order).
    queue: Vec<(Instant, Vec<u8>)>,
    held: Option<Vec<u8>>,
    counts: Counts,
}

impl Pump<'_> {
    fn delay(&mut self) -> Duration {
        let (lo, hi) = self.options.jitter;
        let u: f64 = self.rng.random();
        lo + (hi - lo).mul_f64(u)
    }

    fn schedule(&mut self, now: Instant, datagram: Vec<u8>) {
        let due = now + self.delay();
        let at = self.queue.partition_point(|(d, _)| *d <= due);
        self.queue.insert(at, (due, datagram));
    }

    /// Applies the faults to a datagram that arrived.
    fn arrive(&mut self, now: Instant, datagram: &[u8]) {
        self.counts.received += 1;
        let (lose, duplicate, reorder): (f64, f64, f64) = (self.rng.random(), self.rng.random(), self.rng.random());
        if lose < self.options.loss {
            self.counts.lost += 1;
            return;
        }
        if self.held.is_none() && reorder < self.options.reorder {
            self.counts.reordered += 1;
            self.held = Some(datagram.to_vec());
            return;
        }
        if duplicate < self.options.duplicate {
            self.counts.duplicated += 1;
            self.schedule(now, datagram.to_vec());
        }
        self.schedule(now, datagram.to_vec());
        if let Some(h) = self.held.take() {
            self.schedule(now, h);
        }
    }

    /// Sends the copies that are due; the time until the next one.
    fn release(&mut self, socket: &UdpSocket, to: Option<SocketAddr>) -> Option<Duration> {
        let now = Instant::now();
        let due = self.queue.partition_point(|(d, _)| *d <= now);
        for (_, datagram) in self.queue.drain(..due) {
            match to {
                Some(to) => match socket.send_to(&datagram, to) {
                    Ok(_) => self.counts.sent += 1,
                    Err(e) => {
                        eprintln!("relay: sending to {to} failed: {e}");
                        self.counts.unsent += 1;
                    }
                },
                None => self.counts.unsent += 1, // no client heard from yet
            }
        }
        self.queue.first().map(|(d, _)| d.saturating_duration_since(now))
    }
}

/// The shortest and the longest sleep between two looks at the sockets
/// (the sockets do not block: a socket's receive timeout is counted in the
/// kernel's ticks, several milliseconds late, and would add to every delay).
const MIN_NAP: Duration = Duration::from_micros(10);
const MAX_NAP: Duration = Duration::from_micros(100);
/// Datagrams taken from one socket before the other gets its turn.
const BURST: usize = 64;

/// Takes what arrived on `socket` (up to [`BURST`] datagrams) into `pump`;
/// whether anything did. `keep(from)` says whether a datagram counts.
fn take(socket: &UdpSocket, buf: &mut [u8], pump: &mut Pump<'_>, mut keep: impl FnMut(SocketAddr) -> bool) -> Result<bool, Error> {
    let mut any = false;
    for _ in 0..BURST {
        match socket.recv_from(buf) {
            Ok((n, from)) => {
                if keep(from) {
                    pump.arrive(Instant::now(), &buf[..n]);
                    any = true;
                }
            }
            Err(e) if e.kind() == std::io::ErrorKind::WouldBlock => break,
            // The error of an earlier datagram that nobody received.
            Err(e) if e.kind() == std::io::ErrorKind::ConnectionRefused => continue,
            Err(e) => return Err(Error::Invalid(format!("relay: receiving: {e}"))),
        }
    }
    Ok(any)
}

/// Relays between the clients of `listen` and the server at `to` until
/// idle for `idle_exit`; what it did in each direction.
pub fn relay(listen: &UdpSocket, to: SocketAddr, options: &RelayOptions) -> Result<RelayCounts, Error> {
    options.check()?;
    let any: SocketAddr = if to.is_ipv4() { "0.0.0.0:0" } else { "[::]:0" }.parse().map_err(|e| Error::Invalid(format!("{e}")))?;
    let upstream = UdpSocket::bind(any).map_err(|e| Error::Invalid(format!("relay: a socket towards {to}: {e}")))?;
    for s in [listen, &upstream] {
        s.set_nonblocking(true).map_err(|e| Error::Invalid(format!("relay: {e}")))?;
    }
    let pump = |stream: u64| {
        let mut rng = ChaCha8Rng::seed_from_u64(options.seed);
        rng.set_stream(stream);
        Pump { rng, options, queue: Vec::new(), held: None, counts: Counts::default() }
    };
    let (mut forth, mut back) = (pump(0), pump(1));
    let mut client: Option<SocketAddr> = None;
    let mut buf = vec![0u8; 65536];
    let mut last = Instant::now();
    let mut nap = MIN_NAP;
    loop {
        let came = take(listen, &mut buf, &mut forth, |from| {
            client = Some(from); // the last client heard from gets the replies
            true
        })?;
        let answered = take(&upstream, &mut buf, &mut back, |from| from == to)?;
        let sent = forth.counts.sent + back.counts.sent;
        let next = [forth.release(&upstream, Some(to)), back.release(listen, client)].into_iter().flatten().min();
        let now = Instant::now();
        if came || answered {
            (last, nap) = (now, MIN_NAP);
        } else if forth.counts.sent + back.counts.sent > sent {
            nap = MIN_NAP; // an answer may follow soon
        } else {
            nap = (nap * 2).min(MAX_NAP);
        }
        let idle = now.duration_since(last);
        if idle >= options.idle_exit && next.is_none() {
            forth.counts.unsent += u64::from(forth.held.is_some());
            back.counts.unsent += u64::from(back.held.is_some());
            return Ok(RelayCounts { to_server: forth.counts, to_client: back.counts });
        }
        std::thread::sleep(nap.min(next.unwrap_or(Duration::MAX)).min(options.idle_exit.saturating_sub(idle)));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn options(loss: f64, duplicate: f64, reorder: f64) -> RelayOptions {
        let jitter = (Duration::ZERO, Duration::ZERO);
        RelayOptions { loss, duplicate, reorder, jitter, seed: 7, idle_exit: Duration::from_secs(1) }
    }

    /// The datagrams a pump lets through for the arrivals 0..n, in order.
    fn through(o: &RelayOptions, n: u8) -> (Vec<u8>, Counts, bool) {
        let mut rng = ChaCha8Rng::seed_from_u64(o.seed);
        rng.set_stream(0);
        let mut p = Pump { rng, options: o, queue: Vec::new(), held: None, counts: Counts::default() };
        let now = Instant::now();
        for k in 0..n {
            p.arrive(now, &[k]);
        }
        (p.queue.iter().map(|(_, d)| d[0]).collect(), p.counts, p.held.is_some())
    }

    #[test]
    fn faults_are_deterministic_for_a_seed_and_counted() {
        let o = options(0.1, 0.1, 0.1);
        let (a, ca, held) = through(&o, 200);
        assert_eq!(through(&o, 200), (a.clone(), ca, held));
        assert_eq!(ca.received, 200);
        assert!(ca.lost > 5 && ca.duplicated > 5 && ca.reordered > 5, "{ca}");
        // Every datagram that arrived and was not lost goes on once, twice
        // if duplicated, except one still held back.
        assert_eq!(a.len() as u64, 200 - ca.lost + ca.duplicated - u64::from(held));
        assert_ne!(through(&RelayOptions { seed: 8, ..o }, 200).0, a);
    }

    #[test]
    fn a_reordered_datagram_goes_right_after_the_next_one() {
        let (a, c, _) = through(&options(0.0, 0.0, 1.0), 6);
        // 0 held; 1 goes, then 0; 2 held; 3, 2; 4 held; 5, 4.
        assert_eq!(a, vec![1, 0, 3, 2, 5, 4]);
        assert_eq!(c.reordered, 3);
        let (a, c, _) = through(&options(0.0, 1.0, 0.0), 3);
        assert_eq!(a, vec![0, 0, 1, 1, 2, 2]);
        assert_eq!(c.duplicated, 3);
        let (a, c, _) = through(&options(1.0, 0.0, 0.0), 3);
        assert!(a.is_empty() && c.lost == 3);
    }

    #[test]
    fn relays_both_ways_and_stops_when_idle() {
        let server = UdpSocket::bind("127.0.0.1:0").unwrap();
        let listen = UdpSocket::bind("127.0.0.1:0").unwrap();
        let (to, at) = (server.local_addr().unwrap(), listen.local_addr().unwrap());
        let o = RelayOptions { idle_exit: Duration::from_millis(300), ..options(0.0, 0.0, 0.0) };
        std::thread::scope(|s| {
            let r = s.spawn(|| relay(&listen, to, &o));
            let client = UdpSocket::bind("127.0.0.1:0").unwrap();
            client.set_read_timeout(Some(Duration::from_secs(2))).unwrap();
            server.set_read_timeout(Some(Duration::from_secs(2))).unwrap();
            let mut buf = [0u8; 16];
            for k in 0..5u8 {
                client.send_to(&[k], at).unwrap();
                let (n, relay_side) = server.recv_from(&mut buf).unwrap();
                assert_eq!(&buf[..n], &[k]);
                server.send_to(&[k + 100], relay_side).unwrap();
                let (n, from) = client.recv_from(&mut buf).unwrap();
                assert_eq!((&buf[..n], from), (&[k + 100][..], at));
            }
            let counts = r.join().unwrap().unwrap();
            assert_eq!(counts.to_server.sent, 5);
            assert_eq!(counts.to_client.sent, 5);
        });
    }
}
