"""A notebook widget that sizes a gear from a motion: move angle and time, dwell, profile shape,
load inertia and friction, and the motor.

It builds one :class:`~csfmini.Axis` (``axis``) and keeps every result as an attribute (``profile``, ``phases``, ``duty``, ``ranked``, ``best``,
``motor_duty``, ``motor_check``, ``numbers``), so tests set the controls and check what the user
would see without a browser.

90° in 0.4 s (thirds): ω = (π/2) / 0.2667 = 5.890 rad/s (56.25 r/min), α = ω / 0.1333 = 44.18 rad/s²,
peak torque 0.02 · 44.18 + 0.1 = 0.9836 N·m:

>>> w = MotionSizer(angle=90.0, move_time=0.4, dwell=0.4, load_inertia=0.02, friction=0.1, chart=False)
>>> round(w.numbers["peak output torque [N·m]"], 4), w.numbers["max output speed [r/min]"]
(0.9836, 56.25)
"""

from __future__ import annotations

import html

import ipywidgets as widgets
import numpy as np
import pandas as pd

from ._display import show as _show
from ._panel import Panel, plain as _plain
from ..gear import gear
from ..sizing.axis import Axis
from ..sizing.motion import SHAPES, MotionProfile
from ..sizing.motor import Motor, drive_inertia_ratio, listed_motor_text
from ..sizing.options import REFERENCE_TEMPERATURE, SelectionOptions
from ..sizing.selection import select
from ..units import RPM

__all__ = ["MotionSizer", "EXAMPLE_MOTOR"]

#: an illustrative small servomotor, not a datasheet: 30 W at 3000 r/min is 30 / (3000·2π/60) = 0.0955 N·m
#: rated, three times that at peak, 5000 r/min, a 1e-6 kg·m² rotor
EXAMPLE_MOTOR = Motor(0.0955, 0.286, 5000.0, 1.0e-6, name="example 30 W motor (illustrative)")


class MotionSizer:
    """Size a gear from a point-to-point motion, with its motor.

    Parameters
    ----------
    angle : float
        Move angle [degrees] (the control's unit; the profile is built in rad).
    move_time : float
        Move time [s], > 0.
    dwell : float
        Rest after the move [s], >= 0.
    shape : {"trapezoid", "s-curve"}
        Velocity profile.
    load_inertia : float
        Load inertia at the output [kg·m²].
    friction : float
        Coulomb friction at the output [N·m].
    gravity : float
        Largest gravity torque of the load [N·m] (horizontal at θ = 0).
    return_move : bool
        Move back to the start after the dwell (and dwell again).
    motor : Motor, optional
        The motor (default :data:`EXAMPLE_MOTOR`); its four values are editable controls.
    efficiency : float
        0: the efficiency curves (nominal and pessimistic); else a fixed efficiency in (0, 1].
    options : SelectionOptions, optional
        Other selection assumptions; ``**overrides`` are its fields. Its ``ambient_temperature``
        (default None: the catalog's 20 °C here) is the temperature of the motor checks, in the
        ranking and in the motor check of the best variant alike.
    chart : bool
        Draw the profile plot.

    Examples
    --------
    >>> w = MotionSizer(chart=False)
    >>> w.move_time.value = 0.8   # half the speed, a quarter of the acceleration: 0.8836 / 4 + 0.1
    >>> round(w.numbers["peak output torque [N·m]"], 4)
    0.3209
    """

    def __init__(self, *, angle=90.0, move_time=0.4, dwell=0.4, shape="trapezoid", load_inertia=0.02, friction=0.1,
                 gravity=0.0, return_move=False, motor: Motor | None = None, efficiency=0.0,
                 options: SelectionOptions | None = None, chart: bool = True, **overrides):
        self.options = SelectionOptions.build(options, **overrides)
        self.chart = chart
        m = EXAMPLE_MOTOR if motor is None else motor
        self.motor_name = m.name or "motor"
        box = dict(style={"description_width": "140px"}, layout=widgets.Layout(width="290px"))
        self.angle = widgets.FloatText(value=float(angle), description="angle [°]", **box)
        self.move_time = widgets.FloatSlider(value=float(move_time), min=0.05, max=3.0, step=0.01, description="move time [s]",
                                             readout_format=".2f", **box)
        self.dwell = widgets.FloatText(value=float(dwell), description="dwell [s]", **box)
        self.shape = widgets.Dropdown(options=list(SHAPES), value=shape, description="profile", **box)
        self.return_move = widgets.Checkbox(value=bool(return_move), description="return move")
        self.load_inertia = widgets.FloatText(value=float(load_inertia), description="load inertia [kg·m²]", **box)
        self.friction = widgets.FloatText(value=float(friction), description="friction [N·m]", **box)
        self.gravity = widgets.FloatText(value=float(gravity), description="gravity torque [N·m]", **box)
        self.motor_rated = widgets.FloatText(value=m.rated_torque, description="motor rated [N·m]", **box)
        self.motor_peak = widgets.FloatText(value=m.peak_torque, description="motor peak [N·m]", **box)
        self.motor_speed = widgets.FloatText(value=m.max_speed, description="motor max [r/min]", **box)
        self.motor_inertia = widgets.FloatText(value=m.inertia, description="rotor [kg·m²]", **box)
        self.efficiency = widgets.FloatText(value=float(efficiency), description="efficiency (0: curves)", **box)
        self.verdict = widgets.HTML()
        # the tables as wide as their content (variant codes on one line), side by side or wrapped
        self.table_output = widgets.Output(layout=widgets.Layout(min_width="max-content", flex="0 0 auto", margin="0 2em 0 0"))
        self.motor_output = widgets.Output(layout=widgets.Layout(min_width="max-content", flex="0 0 auto", margin="0 2em 0 0"))
        self.plot_output = widgets.Output()
        self.profile: MotionProfile | None = None
        self.duty = None  # the DutyCycle of the axis
        self.axis: Axis | None = None
        self.ranked: pd.DataFrame | None = None
        self.motor_duty = None
        self.motor_check: pd.DataFrame | None = None
        self.numbers: dict = {}
        self.error: str | None = None
        self.figure = None
        for w in self.controls:
            w.observe(lambda change: self.update(), names="value")
        self.update()

    @property
    def controls(self) -> list:
        """Every input control."""
        return [self.angle, self.move_time, self.dwell, self.shape, self.return_move, self.load_inertia, self.friction,
                self.gravity, self.motor_rated, self.motor_peak, self.motor_speed, self.motor_inertia, self.efficiency]

    @property
    def motor(self) -> Motor:
        """The motor from its controls."""
        return Motor(self.motor_rated.value, self.motor_peak.value, self.motor_speed.value, self.motor_inertia.value,
                     name=self.motor_name)

    @property
    def best(self) -> str | None:
        """The first passing code, or None."""
        if self.ranked is None or not self.ranked["passes"].any():
            return None
        return str(self.ranked.iloc[0]["code"])

    def update(self):
        """Rebuild the profile, the duty, the ranking and the motor check; on bad input keep the last
        results and show the error."""
        try:
            motor = self.motor
            eta = self.efficiency.value or None
            profile = MotionProfile.point_to_point(np.deg2rad(self.angle.value), self.move_time.value,
                                                   dwell=self.dwell.value, shape=self.shape.value,
                                                   return_move=self.return_move.value)
            # one Axis: the motion, the load, the motor and the temperature, each given once
            options = self.options.replace(motor=None, load_inertia=None, ambient_temperature=None, efficiency=eta)
            axis = Axis(profile, load_inertia=self.load_inertia.value, friction_torque=self.friction.value,
                        gravity_torque=self.gravity.value, motor=motor, ambient_temperature=self._temperature,
                        options=options)
            duty = axis.duty
            ranked = select(axis)
        except ValueError as exc:
            self.error = str(exc)
            self.verdict.value = f"<b>error:</b> {html.escape(self.error)}"
            return self.ranked
        self.error = None
        self.profile, self.duty, self.ranked, self.axis = profile, duty, ranked, axis
        best = self.best
        self._motor_side(best, motor, eta)
        self.numbers = self._numbers()
        if best:
            verdict = f"<b>best: {html.escape(best)}</b>"
        else:
            near = self.ranked.set_index("code").loc[self.nearest]
            verdict = (f"<b>no variant passes</b>; nearest {html.escape(self.nearest)}: {int(near['failed_checks'])} "
                       f"checks fail, worst {html.escape(str(near['governing_check']))} (the motor check below is its)")
        if self.motor_check is not None:
            ok = bool(self.motor_check["passes"].all())
            verdict += (f"; {html.escape(motor.label)}: " + ("passes" if ok else "fails ") +
                        ("" if ok else ", ".join(self.motor_check.index[~self.motor_check["passes"]])) +
                        " (decided on the pessimistic end of the curves)" * (eta is None))
        verdict += f"<br>Table 1 motors for {html.escape(self.motor_code)}: {html.escape(self.listed_motors)}"
        self.verdict.value = verdict
        _show(self.table_output, self.summary())
        if self.motor_check is not None:
            _show(self.motor_output, self._motor_table())
        if self.chart:  # a Figure of its own (no pyplot), so nothing is left open
            self.figure = profile.plot(duty)  # the duty's phases: torque and duration
            self.figure.suptitle("the motion and its phase torques")
            _show(self.plot_output, self.figure)
        return self.ranked

    @property
    def _temperature(self) -> float:
        """The ambient temperature of the motor checks [°C]: the options', else the catalog's 20 °C
        (``csfmini.sizing.options.REFERENCE_TEMPERATURE``), so the ranking and the motor check agree."""
        t = self.options.ambient_temperature
        return REFERENCE_TEMPERATURE if t is None else t

    @property
    def nearest(self) -> str | None:
        """The variant nearest to passing when none passes (the largest smallest margin), else None."""
        if self.ranked is None or self.ranked["passes"].any():
            return None
        return str(self.ranked.sort_values("min_margin", ascending=False, kind="stable").iloc[0]["code"])

    def _motor_side(self, best, motor, eta) -> None:
        """The motor duty and check of the best variant (or, when none passes, the nearest one)."""
        code = best or self.nearest
        g = gear(code)
        self.motor_code = code
        self.motor_duty = g.motor_duty(self.axis)  # the axis's duty, rotor, efficiency and temperature
        self.motor_check = self.motor_duty.check(motor)
        self.listed_motors = listed_motor_text(g.size, g.model)

    def _numbers(self) -> dict:
        d, md = self.duty, self.motor_duty
        g = gear(self.motor_code)
        return {
            "peak output torque [N·m]": float(d.peak_torque),
            "average load torque Tav [N·m]": float(d.average_torque),
            "average output speed Nav [r/min]": float(d.average_output_speed),
            "max output speed [r/min]": round(self.profile.max_speed / RPM, 9),
            "phases": d.n_phases,
            "variant for the motor": self.motor_code,
            "motor rms torque, pessimistic [N·m]": md.rms_torque_pessimistic,
            "motor peak torque, pessimistic [N·m]": md.peak_torque_pessimistic,
            "motor max speed [r/min]": md.max_speed,
            "inertia ratio": drive_inertia_ratio(self.axis.load_inertia, g.ratio, g.moment_of_inertia,
                                                 self.axis.motor.inertia),
            "inertia ratio J_L/(R²(J_m + J_g))": md.inertia_ratio(self.axis.load_inertia),
        }

    def summary(self, n: int = 8) -> pd.DataFrame:
        """The top ``n`` candidates with the governing check and the margin."""
        r = self.ranked.head(n)
        return pd.DataFrame({"code": r["code"], "passes": r["passes"], "governing": r["governing_check"],
                             "min margin [%]": (100 * r["min_margin"]).round(1)}).reset_index(drop=True)

    def _motor_table(self) -> pd.DataFrame:
        """The motor check as shown: margins in % with one decimal, as everywhere in the notebooks."""
        shown = self.motor_check.round(5)
        return shown.assign(margin=(100 * self.motor_check["margin"]).round(1)).rename(columns={"margin": "margin [%]"})

    def text(self) -> str:
        """The motion, the verdict and the top three candidates in plain text (what a viewer without
        a kernel shows)."""
        motion = (f"motion sizer: {self.angle.value:g}° in {self.move_time.value:g} s, dwell {self.dwell.value:g} s "
                  f"({self.shape.value}{', and back' if self.return_move.value else ''}), "
                  f"load {self.load_inertia.value:g} kg·m²: {_plain(self.verdict.value)}")
        return motion if self.ranked is None else motion + "\n" + self.summary(3).to_string(index=False)

    def widget(self) -> widgets.Widget:
        """The controls, the verdict, the tables and the plot, to display in a notebook (its text
        form: :meth:`text`)."""
        motion = widgets.VBox([self.angle, self.move_time, self.dwell, self.shape, self.return_move])
        load = widgets.VBox([self.load_inertia, self.friction, self.gravity, self.efficiency])
        motor = widgets.VBox([self.motor_rated, self.motor_peak, self.motor_speed, self.motor_inertia])
        return Panel([widgets.HBox([motion, load, motor], layout=widgets.Layout(flex_flow="row wrap")), self.verdict,
                      widgets.HBox([self.table_output, self.motor_output], layout=widgets.Layout(flex_flow="row wrap")),
                      self.plot_output], summary=self.text)
