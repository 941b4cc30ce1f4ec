"""Type stubs of the extension kingpin._kingpin (the Rust core through the CLI library).

The functions below take the CLI's arguments (``argv``: ``--flag=value`` strings, built by the
wrappers in kingpin/__init__.py from their keyword arguments) and an optional Vehicle object.
Units are SI: m, s, kg, N; speeds in m/s, frequencies in Hz. Each call releases the GIL while
it computes; every error is a ValueError with the CLI's one-line message.
"""

from typing import Any, Dict, List, Optional, Sequence, Tuple, Union
import os

import numpy as np
import numpy.typing as npt

__version__: str
#: The placeholder of ``--vehicle`` when a Vehicle object is given.
VEHICLE_OBJECT: str
#: The placeholder of ``-o FILE`` of the commands whose arrays are returned.
NO_FILE: str

_F64 = npt.NDArray[np.float64]
_Table = Tuple[List[str], List[Union[List[str], _F64, npt.NDArray[np.int64]]], List[str]]

class Vehicle:
    """A complete parameter set: a preset with the FMU's parameters set by name.

    ``Vehicle(preset="corrected", **overrides)``: preset ``corrected`` (section 4.1 with
    k_14 = k_15 = k_16 = 2.5e6 N/m) or ``paper-as-printed``; the keys are the FMU's parameter
    names (the vehicle file's keys without their table), in SI units: masses m_S, m_T, m_11..m_16
    [kg], inertias I_S, I_T [kg m^2], stiffnesses k_1..k_16 [N/m], dampings c_1..c_16 [N s/m],
    lengths L_1S..L_56, l_op [m], v [m/s], g [m/s^2]; the road S_d0 [m^3/rad], Omega_0 [rad/m],
    w, L_min, L_max [m] and f_max [Hz]; the nonlinear options tire_liftoff (bool), v_fr [m/s],
    gap_c_i, gap_r_i [m], k_bs_i [N/m], c_reb_i [N s/m], F_fr_i [N]. Bad values raise
    ValueError naming the key (an unknown key with the closest known one).
    """

    def __init__(self, preset: str = "corrected", **overrides: Union[float, bool]) -> None: ...
    @staticmethod
    def from_toml(path: Union[str, os.PathLike[str]]) -> "Vehicle":
        """Reads a vehicle file (TOML, as ``kingpin params`` writes and ``--vehicle`` reads)."""
    @staticmethod
    def from_toml_str(text: str, name: str = "<string>") -> "Vehicle":
        """Reads a vehicle file's text; ``name`` names it in the errors."""
    def to_toml(self) -> str:
        """The complete set as a vehicle file (``kingpin params``), numbers that load back bit for bit."""
    def to_dict(self) -> Dict[str, Union[float, bool]]:
        """Every parameter by its FMU name, in SI units (tire_liftoff a bool; an unset c_reb_i is c_i)."""
    @property
    def preset(self) -> str:
        """The preset under the parameters."""
    @property
    def overrides(self) -> List[str]:
        """The keys set over the preset, as a vehicle file names them (``road.S_d0``)."""
    def check_stable(self) -> None:
        """Raises ValueError when a pole of the model has Re >= 0 (every response command refuses the set)."""
    def __getitem__(self, name: str) -> float: ...
    def __eq__(self, other: object) -> bool: ...

def frequencies(argv: Sequence[str], vehicle: Optional[Vehicle] = None) -> _Table:
    """``kingpin frequencies``: mode, f_hz [Hz]."""
def spectra(argv: Sequence[str], vehicle: Optional[Vehicle] = None) -> _Table:
    """``kingpin spectra``: omega [rad/s], S_df [m^2 s/rad], H_F_abs [N/m], S_F [N^2 s/rad]."""
def analyze(argv: Sequence[str], vehicle: Optional[Vehicle] = None) -> _Table:
    """``kingpin analyze``: (names, columns, warnings) of road, v [m/s], sigma_F, three_sigma_F, F_stat, F_max, F_min [N]."""
def fatigue(argv: Sequence[str], vehicle: Optional[Vehicle] = None) -> _Table:
    """``kingpin fatigue``: road, v [m/s], k, n_ref, duration [s], nu_p [Hz], DEL_nb, DEL_dirlik, DEL_tb [N] (+ D_*)."""
def extremes(argv: Sequence[str], vehicle: Optional[Vehicle] = None) -> _Table:
    """``kingpin extremes``: the --csv columns (forces in N, rates in Hz and 1/h, duration in s)."""
def mission(argv: Sequence[str], vehicle: Optional[Vehicle] = None) -> Tuple[_Table, Dict[str, Optional[float]]]:
    """``kingpin mission`` (``vehicle``: the set of the segments without their own vehicle file, named
    ``<Vehicle>`` in the vehicle column): (the --csv table of segment, road, v [m/s], vehicle, hours [h], DEL_dirlik [N],
    damage_share (+ DEL_rainflow [N], damage_share_rainflow, rainflow_seconds [s] with --time-domain), the
    --summary-csv row {life_km [km], DEL_life [N], rig_segment, rig_hours [h] (+ DEL_life_rainflow [N],
    rig_hours_rainflow [h])}, None for an empty field)."""
def realize(argv: Sequence[str], vehicle: Optional[Vehicle] = None) -> Dict[str, Any]:
    """``kingpin realize``: {"data": {t [s], zeta_1..zeta_6 [m], F, F_total [N]}, "dt" [s], "F_stat" [N], "df" [Hz]}."""
def simulate(argv: Sequence[str], vehicle: Optional[Vehicle] = None, arrays: bool = True) -> Dict[str, Any]:
    """``kingpin simulate``: {"data": {t [s], zeta_1..zeta_6 [m], F, F_total, N_1..N_6 [N]}, "dt" [s], "summary"}."""
def drive(argv: Sequence[str], vehicle: Optional[Vehicle] = None) -> Dict[str, Any]:
    """``kingpin drive``: {"data": {t [s], zeta_1..zeta_6 [m], F, F_total [N]}, "dt" [s], "F_stat" [N]}."""
def rainflow(x: _F64, argv: Sequence[str]) -> Tuple[_F64, _F64, _F64, Dict[str, float]]:
    """Rainflow of x: (range, mean, count, totals), ranges and means in the unit of x."""
def damage(x: _F64, argv: Sequence[str], c: Optional[float] = None) -> Dict[str, float]:
    """The totals of the rainflow count of x: sum_n_sk, del (unit of x), cycles, ... (+ damage with c)."""
def road_psd(x: _F64, z: _F64, argv: Sequence[str], vehicle: Optional[Vehicle] = None) -> Dict[str, Any]:
    """``kingpin road --csv`` and ``--psd`` of the profile x, z [m]: S_d0 [m^3/rad], w, iso_class, length_m, dx_m, Omega [rad/m], S_d, S_d_fit."""
def read_profile(path: str, resample: Optional[float] = None, track_offset: Optional[float] = None,
                 track_width: Optional[float] = None) -> Tuple[_F64, _F64]:
    """A measured profile (CSV, ASCII columns or OpenCRG): (x [m], z [m])."""
def read_rpc3(path: str) -> Dict[str, Any]:
    """An RPC III file: {"data": {name: values}, "units", "dt" [s], "data_type", "header"}."""
def write_rpc3(path: str, names: Sequence[str], units: Sequence[str], columns: Sequence[_F64], dt: float,
               floating_point: bool = False) -> None:
    """Writes the channels as an RPC III file (dt [s]), atomically."""
def cli_defaults(command: str) -> List[Tuple[str, str]]:
    """The default values of a command's flags, from the CLI's parser: (flag id, default text)."""
