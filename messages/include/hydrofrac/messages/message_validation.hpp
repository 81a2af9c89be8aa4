#pragma once
// Semantic checks of every decoded message, after the FlatBuffers verifier has made it safe to
// read (DESIGN §13): the verifier knows the layout, these know the meaning. protocol::decode
// runs them, so nothing downstream sees a message that breaks one. Each failure is a
// ProtocolError naming the message, the field and the value:
//
//   * interface data: node positions and velocities, injection points, segment pressures and
//     shears, nodal forces finite;
//   * wall mesh: node ids unique, every segment's ends name nodes of the mesh, n1 != n2;
//   * Advance: dt_s > 0, t_start_s finite, n_steps >= 1, substeps >= 1, tolerance finite >= 0;
//   * Configure: dt_s finite >= 0 (0: the fluid chooses), heartbeat interval and peer timeout > 0;
//   * AdvanceResult: t_end_s finite.
//
// Diagnostics are not checked for finiteness: a solver that blew up reports its NaN, and the
// coupler's convergence monitor names the quantity and the step. Sizes are bounded by the
// transport (transport.max_message_bytes). A topology_version that decreases is checked by
// the coupler per participant (RemoteParticipant), since Restore legitimately returns to an
// older one.
#include "hydrofrac/messages/protocol.hpp"

namespace hydrofrac::protocol {

void validate(const Message& message);

}  // namespace hydrofrac::protocol
