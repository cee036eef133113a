#pragma once
/// The lockstep udp_send blocks of this process, so that a lockstep udp_receive that is kept
/// waiting can have them send their latest packets again. Two processes in lockstep each wait
/// for the other's packet; one sent before the other had bound its port (at start-up) or lost
/// on the way would leave both waiting for good. Re-sent packets the peer already has are
/// recognised by their tick and dropped there.

namespace tandem::io {

/// A block that can send its latest packets again (udp_send in lockstep mode).
class Resender {
 public:
  virtual ~Resender() = default;
  /// Sends the latest packets again (the last two: the peer may be one tick behind).
  virtual void resend() const = 0;
};

/// Adds `sender` to the process's lockstep senders (construction; allocates).
void add_lockstep_sender(const Resender* sender);
/// Removes it (destruction).
void remove_lockstep_sender(const Resender* sender);
/// Calls resend() of every lockstep sender of the process; does not allocate.
void resend_lockstep_packets();

}  // namespace tandem::io
