#!/usr/bin/python3
"""A real Modbus master (pymodbus) for the tests: one operation per run, printed on one line.

  modbus_peer.py tcp PORT OP...        Modbus TCP on 127.0.0.1:PORT, unit 1
  modbus_peer.py rtu DEVICE BAUD PARITY SLAVE OP...

OP is one of
  read-input ADDR COUNT | read-holding ADDR COUNT   prints the values, space-separated
  write ADDR VALUE...                               prints "ok"
  concurrent CLIENTS ROUNDS                         CLIENTS connections reading in turn;
                                                    prints "ok" when every read matched
and any Modbus exception prints "exception CODE". Addresses are 0-based PDU addresses.
"""
import sys

from pymodbus.client import ModbusSerialClient, ModbusTcpClient


def result(response):
    if response.isError():
        code = getattr(response, "exception_code", None)
        return f"exception {code}" if code is not None else f"error {response}"
    if hasattr(response, "registers"):
        return " ".join(str(v) for v in response.registers)
    return "ok"


def run(client, op, args, slave):
    if op == "read-input":
        return result(client.read_input_registers(int(args[0]), int(args[1]), slave=slave))
    if op == "read-holding":
        return result(client.read_holding_registers(int(args[0]), int(args[1]), slave=slave))
    if op == "write":
        values = [int(v) for v in args[1:]]
        if len(values) == 1:
            return result(client.write_register(int(args[0]), values[0], slave=slave))
        return result(client.write_registers(int(args[0]), values, slave=slave))
    raise SystemExit(f"unknown operation {op}")


def concurrent(port, clients, rounds):
    """Several masters connected at once, taking turns, all reading the same state."""
    masters = [ModbusTcpClient("127.0.0.1", port=port, timeout=5) for _ in range(clients)]
    for master in masters:
        if not master.connect():
            return "error connect"
    first = None
    for _ in range(rounds):
        for master in masters:
            got = result(master.read_input_registers(0, 60, slave=1))
            if first is None:
                first = got
            if got != first or got.startswith(("exception", "error")):
                return f"mismatch {got}"
    for master in masters:
        master.close()
    return "ok"


def main(argv):
    if argv[1] == "tcp":
        port = int(argv[2])
        op, args = argv[3], argv[4:]
        if op == "concurrent":
            print(concurrent(port, int(args[0]), int(args[1])))
            return 0
        client = ModbusTcpClient("127.0.0.1", port=port, timeout=5, retries=0)
        slave = 1
    else:
        device, baud, parity, slave = argv[2], int(argv[3]), argv[4], int(argv[5])
        op, args = argv[6], argv[7:]
        client = ModbusSerialClient(port=device, baudrate=baud, parity=parity, stopbits=1,
                                    bytesize=8, timeout=2, retries=0)
    if not client.connect():
        print("error connect")
        return 1
    print(run(client, op, args, slave))
    client.close()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
