<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS 0.10 on the loopback interface only: no multicast, unicast discovery
     to 127.0.0.1, so no packet leaves the machine. Tests and the demo pass this file
     through CYCLONEDDS_URI and give every run a domain id of its own.
     Verified with Cyclone 0.10.2 (Verbosity "config" trace and `ss -u -a -p`): the only
     interface selected is lo, discovery goes to 127.0.0.1 ports only, and the one
     transmit socket of each participant is bound to 127.0.0.1; the unicast receive
     sockets are bound to 0.0.0.0, which Cyclone 0.10 always does, but nothing is sent
     from them. MaxAutoParticipantIndex 64 leaves room for many processes per domain;
     domain ids up to 230 keep every port below 65536. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" />
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>64</MaxAutoParticipantIndex>
      <Peers>
        <Peer Address="127.0.0.1" />
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
