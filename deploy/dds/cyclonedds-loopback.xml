<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS 0.10 on the loopback interface only: no multicast, unicast discovery
     to 127.0.0.1, so no packet leaves the machine. Tests and the demo pass this file
     through CYCLONEDDS_URI and give every run a domain id of its own. -->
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
