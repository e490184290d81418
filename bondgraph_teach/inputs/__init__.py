"""What drives a vehicle model: road profiles (deterministic and ISO 8608) and tyre laws."""

from . import roads, tyres

__all__ = ["roads", "tyres"]
