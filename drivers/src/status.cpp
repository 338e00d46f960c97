#include <drivers/status.hpp>

const char* birp::drivers::to_string(Status status) {
  switch (status) {
    case Status::Ok:
      return "ok";
    case Status::Timeout:
      return "timeout";
    case Status::TxBufferFull:
      return "transmit buffer full";
    case Status::Malformed:
      return "malformed";
    case Status::Ignored:
      return "ignored";
    case Status::InvalidArgument:
      return "invalid argument";
    case Status::IoError:
      return "i/o error";
    case Status::SdoAborted:
      return "SDO aborted";
    case Status::ProtocolError:
      return "protocol error";
    case Status::BusOff:
      return "bus-off";
    case Status::DoesNotFit:
      return "does not fit the bus";
    case Status::DriveFault:
      return "drive fault";
    case Status::NotReady:
      return "not ready";
  }
  return "unknown status";
}
