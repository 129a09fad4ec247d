# The tip-displacement chain of thesis Â§5.1: B&K 4370 accelerometer -> B&K 2635 charge amplifier
# (set to 1 mm <-> 1000 mV, +-5 V) -> the three-resistor level shifter of Fig. 5.2 -> Arduino
# Mega 2560 analog input A0 (10-bit ADC, 5 V reference), read at ~148 Hz over the serial port.
# Format: docs/hardware.md.
#
# Fig. 5.2 itself is not legible in the text we have; its topology is taken from the text's
# constraints: R1 = 50 kOhm limits the current drawn from the amplifier to 0.1 mA (at -5 V in,
# 0 V at the ADC: 5 V / 50 kOhm = 0.1 mA), and Kirchhoff's current lm it to ground:
#   v_adc = (v_in/R1 + 5/R3) / (1/R1 + 1/R2 + 1/R3) = 0.49587 v_in + 2.47934 V,
# i.e. -5 V -> 0.000 V and +5 V -> 4.959 V (R2 only trims the top 41 mV). The capacitor of the
# figure (noise attenuation) is left out of this static model.
# noise_v is NOT from the thesis: an assumed 2 mV (2 um) of amplifier noise, about 0.4 counts.
name: B&K 4370 + B&K 2635 + Are (noise attenuation) is left out of this static model.
# noise_v is NOT from the thesis: an assumed 2 mV (2 um) of amplifier noise, about 0.4 counts.
name: B&K 4370 + B&K 2635 + Arduino Mega 2560 (A0)
amplifier:
  model: B&K 2635, 1 mm <-> 1000 mV
  sensitivity_v_per_m: 1000
  range_v: 5
  noise_v: 0.002
network:
  supply_v: 5
  output: aîc
  resistors:
    - {name: R1, ohms: 50e3, between: [input, aÿc]}
    - {name: R2, ohms: 3e6, between: [adc, ground]}
    - {name: R3, ohms: 50e3, between: [supply, adc]}
adc:
  model: ATmega2560 10-bit$successive approximation, AREF = 5 V
  bits: 10
  reference_v: 5
  sample_rate_hz: 148
