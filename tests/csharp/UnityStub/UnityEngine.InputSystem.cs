// COMPILE-ONLY STAND-IN FOR UNITY'S INPUT SYSTEM PACKAGE (com.unity.inputsystem). NOT the package.
//
// The few types and members of UnityEngine.InputSystem that the Unity sample uses, with the
// names and signatures the package documents, so that the sample's ENABLE_INPUT_SYSTEM branch
// compiles with mcs outside Unity (scripts/test_bindings.sh builds it into a separate
// Unity.InputSystem.dll, as in Unity, against the UnityEngine stand-in). Every member throws.
using System;

namespace UnityEngine.InputSystem.Controls
{
    public class ButtonControl
    {
        public bool isPressed { get { throw new NotSupportedException("Input System stand-in: not Unity"); } }
        public bool wasPressedThisFrame { get { throw new NotSupportedException("Input System stand-in: not Unity"); } }
        public bool wasReleasedThisFrame { get { throw new NotSupportedException("Input System stand-in: not Unity"); } }
    }

    public class KeyControl : ButtonControl { }

    public class Vector2Control
    {
        public Vector2 ReadValue() { throw new NotSupportedException("Input System stand-in: not Unity"); }
    }
}

namespace UnityEngine.InputSystem
{
    using UnityEngine.InputSystem.Controls;

    public abstract class InputDevice { }

    public class Pointer : InputDevice
    {
        public Vector2Control position { get { throw new NotSupportedException("Input System stand-in: not Unity"); } }
    }

    public class Mouse : Pointer
    {
        public static Mouse current { get { throw new NotSupportedException("Input System stand-in: not Unity"); } }
        public ButtonControl leftButton { get { throw new NotSupportedException("Input System stand-in: not Unity"); } }
        public ButtonControl rightButton { get { throw new NotSupportedException("Input System stand-in: not Unity"); } }
    }

    public class Keyboard : InputDevice
    {
        public static Keyboard current { get { throw new NotSupportedException("Input System stand-in: not Unity"); } }
        public KeyControl rKey { get { throw new NotSupportedException("Input System stand-in: not Unity"); } }
        public KeyControl spaceKey { get { throw new NotSupportedException("Input System stand-in: not Unity"); } }
    }
}
