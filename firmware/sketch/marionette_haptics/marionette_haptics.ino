// Marionette wearable haptics board (one per arm): an ESP32 (Arduino core) with two hobby servos
// (forearm band, ring), two coin vibration motors on transistor drivers, and the ring's two push
// buttons. All the logic is HapticBoard (firmware/include/marionette_fw/haptic_board.h); this
// sketch only wires it to the hardware. To build it in the Arduino IDE, make firmware/ an Arduino
// library: copy firmware/include/marionette_fw/ and firmware/src/*.cc into
// Arduino/libraries/marionette_fw/src/ (the sources include "marionette_fw/...").
// Not built by the project's CMake (no ESP32 toolchain in Debian); the same logic is tested on
// the host by firmware_test.

#include <ESP32Servo.h>
#include <WiFi.h>
#include <WiFiUdp.h>

#include "marionette_fw/haptic_board.h"

// --- per board -------------------------------------------------------------------------------
const char* kSsid = "marionette";
const char* kPassword = "change-me";
const IPAddress kController(192, 168, 1, 10);  // the TPO controller's address
const uint16_t kControllerPort = 7400;          // where the controller listens for this arm
const uint16_t kBoardPort = 7401;               // where this board listens for commands
const marionette_fw::Arm kArm = marionette_fw::Arm::kRight;
// Pins.
const int kForearmServoPin = 18, kFingerServoPin = 19;
const int kForearmMotorPin = 25, kFingerMotorPin = 26;
const int kButton1Pin = 32, kButton2Pin = 33;  // to ground, internal pull-ups
const int kBatteryPin = 35;                     // through a 1:2 divider
// The user's calibration (marionette haptics calibrate writes these numbers).
const marionette_fw::BeltCalibration kForearmBelt{20.0f, 140.0f, 600.0f};
const marionette_fw::BeltCalibration kFingerBelt{30.0f, 120.0f, 600.0f};
// ----------------------------------------------------------------------------------------------

WiFiUDP udp;
Servo forearm_servo, finger_servo;
marionette_fw::HapticBoard* board = nullptr;

void setup() {
  marionette_fw::HapticBoardConfig config;
  config.arm = kArm;
  config.forearm = kForearmBelt;
  config.finger = kFingerBelt;
  static marionette_fw::HapticBoard the_board(config);
  board = &the_board;
  pinMode(kForearmMotorPin, OUTPUT);
  pinMode(kFingerMotorPin, OUTPUT);
  pinMode(kButton1Pin, INPUT_PULLUP);
  pinMode(kButton2Pin, INPUT_PULLUP);
  forearm_servo.attach(kForearmServoPin);
  finger_servo.attach(kFingerServoPin);
  WiFi.begin(kSsid, kPassword);
  while (WiFi.status() != WL_CONNECTED) delay(100);
  udp.begin(kBoardPort);
}

void loop() {
  const uint32_t now = millis();
  char rx[marionette_fw::kMaxDatagram + 1];
  for (int size = udp.parsePacket(); size > 0; size = udp.parsePacket()) {
    const int n = udp.read(rx, sizeof rx);
    // A datagram over 512 bytes is dropped (and counted) whole: never parse a truncated one.
    if (size > static_cast<int>(marionette_fw::kMaxDatagram) || n <= 0) board->OnDatagram(nullptr, 0, now);
    else board->OnDatagram(rx, static_cast<size_t>(n), now);
  }
  const float battery = 2.0f * analogReadMilliVolts(kBatteryPin) / 1000.0f;  // V
  const float charge = (battery - 3.3f) / (4.2f - 3.3f);                       // LiPo, roughly
  marionette_fw::BoardOutputs out;
  char tx[128];
  const size_t n = board->Step(now, digitalRead(kButton1Pin) == LOW, digitalRead(kButton2Pin) == LOW,
                               charge < 0.0f ? 0.0f : charge > 1.0f ? 1.0f : charge, &out, tx, sizeof tx);
  forearm_servo.write(static_cast<int>(out.forearm_deg + 0.5f));
  finger_servo.write(static_cast<int>(out.finger_deg + 0.5f));
  digitalWrite(kForearmMotorPin, out.forearm_motor ? HIGH : LOW);
  digitalWrite(kFingerMotorPin, out.finger_motor ? HIGH : LOW);
  if (n > 0) {
    udp.beginPacket(kController, kControllerPort);
    udp.write(reinterpret_cast<const uint8_t*>(tx), n);
    udp.endPacket();
  }
  delay(2);
}
