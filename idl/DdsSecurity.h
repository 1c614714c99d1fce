#pragma once

#include <string>

#include "idl/DdsQos.h"

namespace rmpd::dds {

/** DDS Security for a participant: Cyclone's built-in plugins (PKI-DH authentication, permissions
 * access control, AES-GCM crypto) configured from one identity directory as
 * deploy/security/make-pki.sh writes it: identity.pem, identity_key.pem, identity_ca.pem,
 * permissions_ca.pem, governance.p7s, permissions.p7s. Throws std::invalid_argument naming the file
 * that is missing, or the plugins when this Cyclone has none. (Whether the documents are valid and
 * signed, Cyclone decides when the participant is created.) */
Qos securedParticipantQos(const std::string& identityDir);

/** The identity's name: the directory's last component ("client-1"). A secured client uses it as its
 * client id, the one its permissions grant a result partition to. */
std::string identityName(const std::string& identityDir);

}  // namespace rmpd::dds
