<?xml version="1.0" encoding="UTF-8"?>
<!--
  rmpd across hosts of one LAN: a server host and robot/client hosts.
  Use:  CYCLONEDDS_URI=file:///path/to/deploy/cyclonedds-lan.xml   (or rmpd-server - -config FILE)

  Interface: Cyclone picks the first multicast-capable non-loopback interface. On hosts with
  several (wired + wifi + docker bridges), name the one the robots share, e.g.
      <NetworkInterface name="eth0"/>   or   <NetworkInterface address="192.168.1.10"/>
  Discovery uses SPDP multicast (239.255.0.1). Where multicast is blocked (many wifi APs, some
  switches), set AllowMulticast to false and list the server and every client host under Peers.

  Large samples: a Scene carries whole meshes (OMPL.app's Apartment is ~3.3 MB). Messages stay at
  Cyclone's default 14720 B (IP fragments of a 1500-byte MTU on the wire), and data fragments at
  8 KiB; on lossy links (wifi) lower MaxMessageSize to 1400B so that a lost packet costs one small
  retransmission instead of a whole datagram. Reliable reassembly keeps up to 64 samples in
  progress per proxy writer, enough for scenes arriving from several clients at once.
  Liveliness: a server that dies is noticed within the ServerStatus lease (3 s, set in code);
  participants themselves are dropped after LeaseDuration.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface autodetermine="true"/>
      </Interfaces>
      <AllowMulticast>spdp</AllowMulticast>
      <MaxMessageSize>14720B</MaxMessageSize>
      <FragmentSize>8192B</FragmentSize>
    </General>
    <Discovery>
      <LeaseDuration>10s</LeaseDuration>
      <!-- Without multicast:
      <Peers>
        <Peer Address="192.168.1.10"/>
        <Peer Address="192.168.1.11"/>
      </Peers>
      -->
    </Discovery>
    <Internal>
      <SocketReceiveBufferSize min="default"/>
      <DefragReliableMaxSamples>64</DefragReliableMaxSamples>
      <Watermarks>
        <WhcHigh>32MiB</WhcHigh>
      </Watermarks>
    </Internal>
  </Domain>
</CycloneDDS>
