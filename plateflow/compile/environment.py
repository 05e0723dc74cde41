"""Tier 5 of the compiler: incubate, shake, temperature and read (rules 5.1 to 5.4).

* incubate with a temperature: TRANS to the heating plate, TEMPPLATE_ON(°C; room
  temperature is 20 as in the paper), WAIT(s), TRANS back, TEMPPLATE_OFF;
* incubate while shaking: TRANS to the shaker, SHAKE_ON(rpm), WAIT, SHAKE_OFF, TRANS
  back; above or below room temperature SHAKE_ON carries the temperature on a heated
  shaker, and on an unheated one (the reference robot's) the plate incubates on the
  heating plate without shaking, recorded as an assumption;
* incubate without a temperature: WAIT where the plate stands (the bench, at RT);
* shake: as incubate while shaking;
* read: lid on, plate to the analyzer deck, lid off, ANALYZER_OPEN, TRANS into the
  reader, ANALYZER_START(mode, wavelengths), TRANS out, ANALYZER_CLOSE, lid on, plate
  back to its home slot.

Every value is checked against the module limits in the platform file; a stated range
runs at the value closest to ``resolve()`` that both the range and the module allow
(:mod:`plateflow.compile.limits`).  Handling the
text leaves out comes from the platform's ``defaults`` and is recorded as an assumption:
a shake's speed and duration, an incubation's temperature (room temperature: wait where
the plate stands) and its lid.  Chemistry is never defaulted: an incubation without a
duration or a read without a wavelength is a CompileError asking for the value.
"""

from __future__ import annotations

from plateflow.compile import rules
from plateflow.compile.care import cover_in_the_dark
from plateflow.compile.context import CompileContext
from plateflow.compile.home import can_heat_in_place, heats_in_place, note_home
from plateflow.compile.incubator import goes_to_the_incubator, in_the_incubator
from plateflow.compile.limits import LIMIT_SOURCE, Limits, choose, within
from plateflow.compile.limits import stated as stated_text
from plateflow.compile.transport import exchange_slot, lid_off, lid_on, move_plate, trans
from plateflow.model.commands import (
    AnalyzerClose,
    AnalyzerOpen,
    AnalyzerStart,
    ShakeOff,
    ShakeOn,
    TempPlateOff,
    TempPlateOn,
    Wait,
)
from plateflow.model.platform_modules import fluorescence_outside
from plateflow.model.protocol import IncubateStep, LidStep, ReadStep, ShakeStep
from plateflow.model.quantities import ROOM_TEMPERATURE_RANGE, Range, resolve
from plateflow.model.reader_settings import settings_of


def _checked_duration(ctx: CompileContext, seconds: float, what: str) -> float:
    if seconds < 0:
        raise ctx.fail(f"the {what} duration is {seconds:g} s: it cannot be negative")
    return seconds


def _incubation_duration(ctx: CompileContext, value: float | Range | None) -> float:
    seconds = resolve(value)
    if seconds is None:
        raise ctx.fail("no incubation duration is given: state how long in the text, e.g. "
                       "'Incubate for 1 hour at room temperature' (incubation times are "
                       "never assumed)")
    return _checked_duration(ctx, seconds, "incubation")


def _shake_duration(ctx: CompileContext, value: float | Range | None) -> float:
    seconds = resolve(value)
    if seconds is None:
        seconds = ctx.platform.defaults.shake_duration_s
        ctx.assume("duration_s", seconds, "s",
                   f"duration not stated, shook for the platform default {seconds:g} s")
    return _checked_duration(ctx, seconds, "shaking")


def _shake_speed(ctx: CompileContext, value: float | Range | None) -> float:
    """A shake step's speed: as stated, else the platform default (an assumption)."""
    if value is None:
        rpm = ctx.platform.defaults.shake_rpm
        ctx.assume("speed_rpm", rpm, "rpm",
                   f"speed not stated, used the platform default {rpm:g} rpm")
        return rpm
    return _speed(ctx, value, "speed_rpm")


def _speed(ctx: CompileContext, value: float | Range, parameter: str) -> float:
    shaker = ctx.platform.modules.shaker
    return within(ctx, value, Limits(shaker.min_rpm, shaker.max_rpm, "the shaker", "rpm"),
                  parameter)


def _shake(ctx: CompileContext, seconds: float, rpm: float, wait_rule: str,
           temperature: float | None = None) -> None:
    home = ctx.plate_at
    assert home is not None
    note_home(ctx)
    move_plate(ctx, ctx.platform.modules.shaker.slot)
    ctx.emit(ShakeOn, rules.SHAKE, speed_rpm=rpm, temperature_c=temperature)
    ctx.emit(Wait, wait_rule, seconds=seconds)
    ctx.emit(ShakeOff, rules.SHAKE)
    move_plate(ctx, home)


def _stated_temperature(ctx: CompileContext, step: IncubateStep) -> float | Range | None:
    """The incubation temperature as stated (°C or a range), the default, or None (bench)."""
    if step.temperature_c is not None:
        return step.temperature_c
    default = ctx.platform.defaults.incubation_temperature
    if isinstance(default, str):  # "room temperature": no module, the plate stays put
        ctx.assume("temperature_c", default, "",
                   "temperature not stated, incubated at room temperature without the "
                   "heating plate (platform default)")
        return None
    ctx.assume("temperature_c", default, "°C",
               f"temperature not stated, used the platform default {default:g} °C")
    return default


def _at_room_temperature(value: float | Range) -> bool:
    """Whether the plate needs no heating or cooling: the resolved value is room temperature."""
    low, high = ROOM_TEMPERATURE_RANGE
    number = resolve(value)
    return number is not None and low <= number <= high


def _heater_limits(ctx: CompileContext) -> Limits:
    heater = ctx.platform.modules.heating_plate
    return Limits(heater.min_c, heater.max_c, "the heating plate", "°C")


def _shaker_heat(ctx: CompileContext, stated: float | Range) -> float | None:
    """The temperature a heated shaker runs for ``stated``; None if it cannot (or is unheated)."""
    modules = ctx.platform.modules
    span = modules.shaker.temperature_range(modules.heating_plate)
    if span is None:
        return None
    limits = Limits(span[0], span[1], "the heated shaker", "°C")
    if choose(stated, limits) is None:
        return None
    return within(ctx, stated, limits, "temperature_c")


def _drop_shaking(ctx: CompileContext, stated: float | Range, rpm: float | Range) -> None:
    """Record that a heated, shaken incubation runs on the heating plate, unshaken."""
    modules = ctx.platform.modules
    span = modules.shaker.temperature_range(modules.heating_plate)
    why = (f"the shaker of platform {ctx.platform.id} is not heated, so it cannot shake and "
           "heat at once" if span is None else
           f"the heated shaker of platform {ctx.platform.id} holds {span[0]:g} to {span[1]:g} "
           "°C only")
    ctx.assume("shake_rpm", "dropped", "",
               f"stated shaking at {stated_text(rpm, 'rpm')} at {stated_text(stated, '°C')}; "
               f"{why}: incubated on the heating plate without shaking (shake by hand, or "
               "drop the temperature to shake at room temperature)", source=LIMIT_SOURCE)


def _moved_by_hand(ctx: CompileContext, step: IncubateStep, stated: float | Range | None
                   ) -> bool:
    """Whether this incubation carries the plate by hand onto the temperature module and
    back (a robot without a gripper).  A lid put on and taken off then rides on those
    stops (the export merges a lid request into the move beside it, ``export/trips.py``),
    so covering the plate costs the run no stop of its own.  A look only: records nothing."""
    backend = ctx.platform.backend
    if backend is None or backend.gripper or step.shake_rpm is not None or stated is None:
        return False
    if ctx.platform.walk_away.room_temperature_on_deck and _at_room_temperature(stated):
        return False
    celsius = resolve(stated)
    if celsius is None or can_heat_in_place(ctx, celsius):
        return False
    return ctx.platform.modules.heating_plate.slot != ctx.plate_at


def _cover_by_default(ctx: CompileContext, temperature: float | None,
                      seconds: float = 0.0, rides: bool = False) -> bool:
    """Whether the lid policy covers an incubation whose text says nothing about a lid
    (``rides``: the lid goes on and off at plate moves by hand the run makes anyway)."""
    policy = ctx.platform.defaults.incubation_lid
    heated = temperature is not None and temperature > ROOM_TEMPERATURE_RANGE[1]
    overnight = ctx.platform.walk_away.cover_after_s
    if not ctx.lid_on and overnight is not None and seconds >= overnight:
        ctx.assume("covered", "on", "",
                   f"lid not stated, covered the plate for an incubation of "
                   f"{seconds / 3600:g} h (at least {overnight / 3600:g} h: against "
                   "evaporation)")
        return True
    walk = ctx.platform.walk_away
    if (not ctx.lid_on and walk.heated_from_c is not None and temperature is not None
            and temperature >= walk.heated_from_c and policy != "cover-all"):
        if walk.heated_cover == "lid" or rides:
            how = ("; the lid goes on and comes off at the stops the run makes anyway to move "
                   "the plate onto the temperature module and back") if rides else ""
            ctx.assume("covered", "on", "",
                       f"lid not stated, covered the plate for the incubation at "
                       f"{temperature:g} °C (at least {walk.heated_from_c:g} °C: against "
                       f"evaporation){how}")
            return True
        ctx.assume("covered", "off", "",
                   f"lid not stated, the plate stays uncovered for {seconds / 60:g} min at "
                   f"{temperature:g} °C: a lid costs two pauses on this robot (no gripper), "
                   "so expect some evaporation, most in the edge wells; if the run is "
                   "attended, pause it before this step, put a lid on, and take it off when "
                   "the incubation ends")
        return False
    if ctx.lid_on or not (policy == "cover-all" or (policy == "cover-heated" and heated)):
        return False
    reason = "above room temperature" if policy == "cover-heated" else "during incubations"
    ctx.assume("covered", "on", "",
               f"lid not stated, covered the plate {reason} (platform lid policy {policy})")
    return True


def incubate(ctx: CompileContext, step: IncubateStep) -> None:
    """Rules 5.1 and 5.3 (and 5.2 when shaken): hold the plate for the stated time.

    Shaken at room temperature: on the shaker.  Shaken and heated (or cooled): on a
    heated shaker at that temperature when the platform has one that reaches it, else
    on the heating plate without shaking (an assumption: temperature is the assay's
    condition, shaking only helps it along).
    """
    seconds = _incubation_duration(ctx, step.duration_s)
    if goes_to_the_incubator(ctx, step):  # 5% CO2, a humidified incubator: not the deck
        in_the_incubator(ctx, step, seconds, step.temperature_c)
        return
    stated = _stated_temperature(ctx, step)
    shaken = step.shake_rpm
    # In the dark: covered against light (unless the text says uncovered: a dark room).
    covered = step.covered
    rides = _moved_by_hand(ctx, step, stated)
    if step.dark and covered is None and cover_in_the_dark(ctx, rides):
        covered = True
    if shaken is not None and (stated is None or _at_room_temperature(stated)):
        rpm = _speed(ctx, shaken, "shake_rpm")
        if covered or (covered is None and _cover_by_default(ctx, None, seconds)):
            lid_on(ctx)
        _shake(ctx, seconds, rpm, rules.INCUBATE)
        return
    if shaken is not None:
        assert stated is not None
        heat = _shaker_heat(ctx, stated)
        if heat is not None:
            rpm = _speed(ctx, shaken, "shake_rpm")
            if covered or (covered is None and _cover_by_default(ctx, heat, seconds)):
                lid_on(ctx)
            _shake(ctx, seconds, rpm, rules.INCUBATE, temperature=heat)
            return
        _drop_shaking(ctx, stated, shaken)
    temperature = (within(ctx, stated, _heater_limits(ctx), "temperature_c")
                   if stated is not None else None)
    if (temperature is not None and ctx.platform.walk_away.room_temperature_on_deck
            and _at_room_temperature(temperature)):
        ctx.assume("temperature_c", temperature, "°C",
                   f"{temperature:g} °C is room temperature: the plate stays on the deck "
                   "(no temperature module, no plate move)")
        temperature = None
    if covered or (covered is None and _cover_by_default(ctx, temperature, seconds, rides)):
        lid_on(ctx)
    if temperature is None:
        ctx.emit(Wait, rules.INCUBATE, seconds=seconds)
        return
    if heats_in_place(ctx, temperature):  # the plate lives on the heated shaker
        ctx.emit(TempPlateOn, rules.TEMPERATURE, temperature_c=temperature)
        ctx.emit(Wait, rules.INCUBATE, seconds=seconds)
        ctx.emit(TempPlateOff, rules.TEMPERATURE)
        return
    heater = ctx.platform.modules.heating_plate
    home = ctx.plate_at
    assert home is not None
    move_plate(ctx, heater.slot)
    ctx.emit(TempPlateOn, rules.TEMPERATURE, temperature_c=temperature)
    ctx.emit(Wait, rules.INCUBATE, seconds=seconds)
    move_plate(ctx, home)
    ctx.emit(TempPlateOff, rules.TEMPERATURE)


def shake(ctx: CompileContext, step: ShakeStep) -> None:
    """Rule 5.2: shake the plate on the shaker (speed and time as stated, else the defaults)."""
    rpm = _shake_speed(ctx, step.speed_rpm)
    _shake(ctx, _shake_duration(ctx, step.duration_s), rpm, rules.SHAKE)


def _check_wavelengths(ctx: CompileContext, step: ReadStep) -> float | None:
    reader = ctx.platform.modules.reader
    if step.mode not in reader.modes:
        raise ctx.fail(f"the reader of platform {ctx.platform.id} cannot measure {step.mode} "
                       f"(it does {', '.join(reader.modes)})")
    wavelength = resolve(step.wavelength_nm)
    if step.mode == "absorbance":
        if wavelength is None:
            raise ctx.fail("no absorbance wavelength is given: state it in the text, e.g. "
                           "'Read the absorbance at 450 nm' (read wavelengths are never "
                           "assumed)")
        limits = reader.absorbance_nm
        for value in [wavelength, *step.reference_nm]:
            if not limits.min <= value <= limits.max:
                raise ctx.fail(f"{value:g} nm is outside the reader's absorbance range "
                               f"{limits.min:g} to {limits.max:g} nm")
    elif step.mode == "fluorescence" and (step.excitation_nm is None
                                          or step.emission_nm is None):
        raise ctx.fail("a fluorescence read needs its excitation and emission wavelengths: "
                       "state them in the text, e.g. 'read fluorescence at Ex 485 nm / Em "
                       "535 nm'")
    elif step.mode == "fluorescence" and (problem := fluorescence_outside(
            reader, step.excitation_nm, [step.emission_nm, *step.extra_emission_nm])):
        raise ctx.fail(problem)
    return wavelength


def _program(step: ReadStep) -> dict:
    """The kinetic cycle and temperature of a read, for ANALYZER_START: one reader
    program of ``count`` reads, the plate staying in the reader meanwhile."""
    out: dict = {}
    interval = resolve(step.interval_s)
    if step.count > 1 and interval:
        out.update(reads=step.count, interval_s=interval)
    temperature = resolve(step.temperature_c)
    if temperature is not None:
        out["temperature_c"] = temperature
    return out


def read(ctx: CompileContext, step: ReadStep) -> None:
    """Rule 5.4 with the transport rules: the read path through the three handlers."""
    wavelength = _check_wavelengths(ctx, step)
    home = ctx.plate_at
    assert home is not None
    reader_slot = ctx.platform.modules.reader.slot
    staging = (exchange_slot(ctx, reader_slot.deck) if reader_slot.deck != home.deck
               else home)
    move_plate(ctx, staging)
    lid_off(ctx)
    ctx.emit(AnalyzerOpen, rules.READ)
    trans(ctx, reader_slot)
    ctx.emit(AnalyzerStart, rules.READ, mode=step.mode, wavelength_nm=wavelength,
             reference_nm=list(step.reference_nm), excitation_nm=step.excitation_nm,
             emission_nm=step.emission_nm, **_program(step), **settings_of(step))
    trans(ctx, staging)
    ctx.emit(AnalyzerClose, rules.READ)
    move_plate(ctx, home)


def lid(ctx: CompileContext, step: LidStep) -> None:
    """Rule 4.4: put the lid on or take it off (nothing to do if it already is)."""
    if step.action == "on":
        lid_on(ctx)
    else:
        lid_off(ctx)
