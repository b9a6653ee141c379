// The ds crate's UDP codec in a loop: UdpResponsePacket::decode over a robot reply's 8-byte
// header and UdpControlPacket::encode of a control packet with 6 joysticks. Prints one JSON line:
// ns per call (the best of ROUNDS rounds of CALLS calls, 5 by default), what the decode read and
// the encode wrote, which bench/codec.ts checks against its own before it prints a figure.
use ds::proto::udp::inbound::UdpResponsePacket;
use ds::proto::udp::outbound::types::tags::{Joysticks, Tag};
use ds::proto::udp::outbound::types::{Alliance, Control};
use ds::proto::udp::outbound::UdpControlPacket;
use std::time::Instant;

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{:02x}", b)).collect()
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let reply: Vec<u8> = (0..args[1].len()).step_by(2).map(|i| u8::from_str_radix(&args[1][i..i + 2], 16).unwrap()).collect();
    let calls: u64 = args[2].parse().unwrap();
    let rounds: u32 = args.get(3).map_or(5, |r| r.parse().unwrap());
    let (mut decode_ns, mut encode_ns) = (f64::MAX, f64::MAX);
    let mut sink = 0u64;
    let packet = UdpControlPacket {
        seqnum: 1,
        control: Control::ENABLED | Control::TELEOP,
        request: None,
        alliance: Alliance::new_blue(2),
        tags: (0..6)
            .map(|_| Box::new(Joysticks::new(vec![-9, 3, 0, 27, -9, 3], vec![false; 10], vec![-1])) as Box<dyn Tag>)
            .collect(),
    };
    let mut encoded = vec![];
    for _ in 0..rounds {
        let t = Instant::now();
        for i in 0..calls {
            let mut buf = &reply[..];
            let (r, _) = UdpResponsePacket::decode(&mut buf).unwrap();
            sink = sink.wrapping_add(r.seqnum as u64 + i).wrapping_add(r.battery as u64);
        }
        decode_ns = decode_ns.min(t.elapsed().as_nanos() as f64 / calls as f64);
        let t = Instant::now();
        for _ in 0..calls {
            encoded = packet.encode();
            sink = sink.wrapping_add(encoded.len() as u64);
        }
        encode_ns = encode_ns.min(t.elapsed().as_nanos() as f64 / calls as f64);
    }
    let mut buf = &reply[..];
    let (r, _) = UdpResponsePacket::decode(&mut buf).unwrap();
    println!(
        "{{\"decodeNs\":{:.2},\"encodeNs\":{:.2},\"decoded\":{{\"sequence\":{},\"status\":{},\"trace\":{},\"battery\":{},\"requestDate\":{}}},\"encoded\":\"{}\",\"sink\":{}}}",
        decode_ns, encode_ns, r.seqnum, r.status.bits(), r.trace.bits(), r.battery, r.need_date, hex(&encoded), sink % 10
    );
}
