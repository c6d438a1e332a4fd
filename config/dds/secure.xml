<?xml version="1.0" encoding="UTF-8"?>
<!-- loopback.xml with DDS Security: authentication (PKI-DH), access control (signed governance
     and permissions) and encryption of discovery, liveliness and data.  The material comes from
     launch_scripts/make_certs.sh DIR; every process sets WINDLOADS_CERTS=DIR and WINDLOADS_ROLE
     (section, motion, gust, recorder or monitor).  The plugins are Debian's (libddsc0debian). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General><Interfaces><NetworkInterface address="127.0.0.1"/></Interfaces><AllowMulticast>false</AllowMulticast></General>
    <Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>60</MaxAutoParticipantIndex><Peers><Peer address="127.0.0.1"/></Peers></Discovery>
    <Internal>
      <HeartbeatInterval min="2ms" minsched="5ms">5ms</HeartbeatInterval>
      <NackDelay>1ms</NackDelay>
      <SocketReceiveBufferSize min="default" max="4MB"/>
      <Watermarks><WhcHigh>4MB</WhcHigh></Watermarks>  <!-- see loopback.xml -->
    </Internal>
    <Security>
      <Authentication>
        <Library path="/usr/lib/x86_64-linux-gnu/libddsc0debian/libdds_security_auth.so" initFunction="init_authentication" finalizeFunction="finalize_authentication"/>
        <IdentityCA>file:${WINDLOADS_CERTS}/ca_cert.pem</IdentityCA>
        <IdentityCertificate>file:${WINDLOADS_CERTS}/${WINDLOADS_ROLE}_cert.pem</IdentityCertificate>
        <PrivateKey>file:${WINDLOADS_CERTS}/${WINDLOADS_ROLE}_key.pem</PrivateKey>
      </Authentication>
      <AccessControl>
        <Library path="/usr/lib/x86_64-linux-gnu/libddsc0debian/libdds_security_ac.so" initFunction="init_access_control" finalizeFunction="finalize_access_control"/>
        <PermissionsCA>file:${WINDLOADS_CERTS}/ca_cert.pem</PermissionsCA>
        <Governance>file:${WINDLOADS_CERTS}/governance.p7s</Governance>
        <Permissions>file:${WINDLOADS_CERTS}/permissions.p7s</Permissions>
      </AccessControl>
      <Cryptographic>
        <Library path="/usr/lib/x86_64-linux-gnu/libddsc0debian/libdds_security_crypto.so" initFunction="init_crypto" finalizeFunction="finalize_crypto"/>
      </Cryptographic>
    </Security>
  </Domain>
</CycloneDDS>
