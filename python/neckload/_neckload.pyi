# Type stubs of the native module (python/src/lib.rs). The public API is
# neckload.Model (python/neckload/__init__.py), which wraps this class.
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np
import numpy.typing as npt

__version__: str

class Model:
    @staticmethod
    def builtin(name: str) -> "Model": ...
    @staticmethod
    def from_text(text: str, origin: str = "<text>") -> "Model": ...
    @staticmethod
    def from_file(path: str) -> "Model": ...
    @staticmethod
    def builtin_names() -> List[str]: ...
    @property
    def name(self) -> str: ...
    @property
    def label(self) -> str: ...
    @property
    def coordinates(self) -> List[Tuple[str, str, float, float]]: ...
    @property
    def head_ranges_deg(self) -> List[Tuple[str, Tuple[float, float]]]: ...
    @property
    def muscles(self) -> List[str]: ...
    @property
    def joints(self) -> List[str]: ...
    def _solve(
        self,
        head_deg: Sequence[float],
        coordinates_deg: Sequence[Tuple[str, float]],
        loads: Dict[str, Any],
        options: Dict[str, Any],
    ) -> str: ...
    def _solve_batch(
        self,
        angles: Optional[npt.NDArray[np.float64]],
        coordinates: Optional[npt.NDArray[np.float64]],
        loads: Dict[str, Any],
        options: Dict[str, Any],
        run: Dict[str, Any],
    ) -> Dict[str, Any]: ...
    def _sweep(
        self,
        angle: str,
        start: Optional[float],
        stop: Optional[float],
        step: float,
        head_deg: Sequence[float],
        loads: Dict[str, Any],
        options: Dict[str, Any],
    ) -> Tuple[str, int, int]: ...
    def _simulate(self, arg: Dict[str, Any]) -> str: ...
    def _strength(
        self,
        head_deg: Sequence[float],
        loads: Dict[str, Any],
        options: Dict[str, Any],
        arg: Dict[str, Any],
    ) -> str: ...
    def _strength_batch(
        self,
        angles: npt.NDArray[np.float64],
        loads: Dict[str, Any],
        options: Dict[str, Any],
        arg: Dict[str, Any],
        threads: Optional[int],
    ) -> Dict[str, Any]: ...
    def __reduce__(self) -> Tuple[Any, Tuple[Any, ...]]: ...
