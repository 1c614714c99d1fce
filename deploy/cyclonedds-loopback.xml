<?xml version="1.0" encoding="UTF-8"?>
<!--
  rmpd on one host: every process talks over the loopback interface only, nothing leaves the machine.
  Use:  CYCLONEDDS_URI=file://$PWD/deploy/cyclonedds-loopback.xml   (or rmpd-server - -config FILE)
  The tests use it with a domain id of their own each.

  Discovery: loopback has no multicast, so participants find each other by unicast: each takes a
  participant index (auto) and probes the ports of indices 0..MaxAutoParticipantIndex on 127.0.0.1.
  Raise MaxAutoParticipantIndex if more than 60 rmpd processes share one domain on one host.

  Large samples: a Scene carries whole meshes (OMPL.app's Apartment: ~37k triangles, ~3.3 MB on the
  wire). Loopback's MTU is 64 KiB, so messages and fragments are made as large as UDP allows: ~55
  fragments instead of ~2500 at Cyclone's 1344-byte default, and retransmissions may use the same
  size. Measured here: a 37k-triangle Scene arrives 120-150 ms after dds_write, a 200k-triangle one
  (18 MB) in ~620 ms; with Cyclone's defaults the 37k one took ~240 ms.
  The writer history may hold a few such scenes unacknowledged (WhcHigh) before writes throttle.
  The socket receive buffer is asked to grow to Cyclone's default target (1 MiB) without failing on
  hosts whose net.core.rmem_max is smaller: an explicit minimum would make startup fail there.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <MaxMessageSize>65500B</MaxMessageSize>
      <MaxRexmitMessageSize>65500B</MaxRexmitMessageSize>
      <FragmentSize>62000B</FragmentSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>60</MaxAutoParticipantIndex>
      <Peers>
        <Peer Address="127.0.0.1"/>
      </Peers>
    </Discovery>
    <Internal>
      <SocketReceiveBufferSize min="default"/>
      <Watermarks>
        <WhcHigh>32MiB</WhcHigh>
      </Watermarks>
    </Internal>
    <!-- To debug discovery or transport, uncomment:
    <Tracing>
      <Verbosity>config</Verbosity>
      <OutputFile>cyclonedds-${CYCLONEDDS_PID}.log</OutputFile>
    </Tracing>
    -->
  </Domain>
</CycloneDDS>
