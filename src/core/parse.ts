/**
 * Text a person typed (a playground field, an HTML attribute), read strictly: it is a
 * number only when written in plain decimal (digits, an optional sign and fraction), so
 * "0x10", "1e309", "1_000" or an empty field are refused with a message quoting the
 * text, never read as 16, Infinity or 0. The core then checks the range.
 */
import { quoted } from './check.js';

/** The number written in `raw` for parameter `name`; `unlimited`: "Infinity" (or "inf", "off", "none") is allowed and means Infinity. */
export function parseField(name: string, raw: string, unlimited = false): number {
  const text = raw.trim();
  if (unlimited && /^(\+?inf(inity)?|off|none)$/i.test(text)) return Infinity;
  const value = /^[+-]?(\d+(\.\d*)?|\.\d+)$/.test(text) ? Number(text) : NaN;
  if (!Number.isFinite(value)) {
    const allowed = unlimited ? 'a decimal number, or Infinity for no limit' : 'a decimal number';
    throw new RangeError(`${name}: ${quoted(raw)} is not ${allowed}`);
  }
  return value;
}
