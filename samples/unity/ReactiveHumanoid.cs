// react_c Unity sample: a Humanoid character that reacts physically to mouse-click pushes.
//
// Each frame (LateUpdate, after the Animator has posed the bones):
//   1. the Animator's pose is read from the Humanoid bones and set as the character's target
//      pose (rc_character_set_target_pose);
//   2. a left click casts a ray from the camera; at the hit point the nearest ragdoll body gets
//      a short force along the ray (rc_character_apply_force at that world point);
//   3. the world is stepped by Time.deltaTime (once per frame, shared by every character);
//   4. back in KINEMATIC after a recovery, the library's re-alignment (where the character now
//      stands: rc_character_get_alignment) is applied to this GameObject's transform and then
//      cleared (rc_character_set_alignment to identity), and the target pose is read again from
//      the moved rig, so the character stays where it recovered instead of snapping back;
//   5. the output body transforms are written back to the bones in every phase (in KINEMATIC
//      they are the Animator's pose, moved by the alignment until it is cleared).
// Press R to put a fallen character back under animation control.
//
// Input: the Input System package's Mouse and Keyboard when the project uses it
// (ENABLE_INPUT_SYSTEM; Project Settings > Player > Active Input Handling), else the legacy
// Input class.
//
// Frames: react_c is right-handed, Unity left-handed; ReactC.Unity.UnityFrame converts
// (z -> -z, quaternion (x, y, z, w) -> (-x, -y, z, w)).
//
// Bones and bodies: at Start the component measures each bone in the rig's current pose and
// stores a rotation offset per body so that bone rotation = body rotation * offset, with the
// bone's direction (to its end bone) turned onto the ragdoll's bind direction (limbs down,
// spine up, feet forward). Start the scene with the character in its rest pose (T- or A-pose
// are both fine: the arm directions are aligned, not assumed).
using System;
using ReactC;
using ReactC.Unity;
using UnityEngine;
#if ENABLE_INPUT_SYSTEM
using UnityEngine.InputSystem;
#endif

[RequireComponent(typeof(Animator))]
[DisallowMultipleComponent]
[AddComponentMenu("react_c/Reactive Humanoid")]
public class ReactiveHumanoid : MonoBehaviour
{
    [Header("Character")]
    [Tooltip("Height of the ragdoll (m); 0 measures it from the rig's hips height.")]
    public float height = 0f;
    [Tooltip("Mass of the ragdoll (kg); 0 takes the library default.")]
    public float mass = 0f;

    [Header("Push on click")]
    public Camera pushCamera;
    [Tooltip("Impulse of one click (N*s), spread over pushDuration. 60 on the belly takes steps; 200 falls.")]
    public float pushImpulse = 60f;
    [Range(0.01f, 1f)] public float pushDuration = 0.1f;
    public float maxRayDistance = 100f;

    [Header("Debug")]
    public bool drawBodies = true;

    // One world for every ReactiveHumanoid in the scene, stepped once per frame.
    static World s_world;
    static int s_users;
    static int s_lastStepFrame = -1;

    Animator _animator;
    Character _character;
    readonly Transform[] _bones = new Transform[RC.BODY_COUNT];
    readonly Quaternion[] _offsets = new Quaternion[RC.BODY_COUNT];
    Vector3 _pelvisOffset; // pelvis body origin relative to the hips bone, in the hips bone's frame
    Vec3[] _halfExtents;
    rc_pose _target;
    readonly Quaternion[] _bodyRotations = new Quaternion[RC.BODY_COUNT];

    void Start()
    {
        _animator = GetComponent<Animator>();
        if (!_animator.isHuman)
        {
            Debug.LogError("ReactiveHumanoid needs a Humanoid Animator (Rig: Animation Type Humanoid).");
            enabled = false;
            return;
        }
        for (int b = 0; b < RC.BODY_COUNT; ++b)
            _bones[b] = _animator.GetBoneTransform(HumanoidMap.BodyBones[b]);
        if (_bones[RC.BODY_CHEST] == null) _bones[RC.BODY_CHEST] = _animator.GetBoneTransform(HumanBodyBones.UpperChest);
        for (int b = 0; b < RC.BODY_COUNT; ++b)
        {
            if (_bones[b] == null && b != RC.BODY_CHEST)
            {
                Debug.LogError("ReactiveHumanoid: the rig has no " + HumanoidMap.BodyBones[b] + " bone.");
                enabled = false;
                return;
            }
        }

        if (s_world == null) s_world = new World();
        s_users++;

        rc_character_def def = ReactCLib.DefaultCharacterDef();
        if (height > 0f) def.height = height;
        else
        {
            // the hips bone sits at about the hip joints' height: scale the default ragdoll to it
            float hipsHeight = _bones[RC.BODY_PELVIS].position.y - transform.position.y;
            rc_proportions p = ReactCLib.ResolveProportions(def);
            if (hipsHeight > 0.1f) def.height = def.height * hipsHeight / p.pelvis_height;
        }
        if (mass > 0f) def.mass = mass;
        def.position = UnityFrame.ToReact(transform.position);
        def.heading = UnityFrame.HeadingFromUnityForward(transform.forward);
        try
        {
            _character = s_world.AddCharacter(def);
        }
        catch (ReactCException e)
        {
            Debug.LogError("ReactiveHumanoid: " + e.Message);
            enabled = false;
            return;
        }
        _halfExtents = _character.GetBodySizes();
        Calibrate();
    }

    // Offsets between the ragdoll's bind pose (the state right after creation) and the rig.
    void Calibrate()
    {
        rc_transform[] bind = _character.GetBodyTransforms();
        Quaternion facing = UnityFrame.ToUnity(bind[RC.BODY_PELVIS].rotation); // heading only
        for (int b = 0; b < RC.BODY_COUNT; ++b)
        {
            Transform bone = _bones[b];
            if (bone == null) continue;
            Quaternion align = Quaternion.identity;
            Transform end = HumanoidMap.BodyEndBones[b] == HumanBodyBones.LastBone
                ? null : _animator.GetBoneTransform(HumanoidMap.BodyEndBones[b]);
            if (end != null)
            {
                Vector3 boneDir = end.position - bone.position;
                Vector3 bindDir = facing * UnityFrame.ToUnity(HumanoidMap.BindDirections[b]);
                if (boneDir.sqrMagnitude > 1e-8f) align = Quaternion.FromToRotation(boneDir, bindDir);
            }
            Quaternion body = UnityFrame.ToUnity(bind[b].rotation);
            _offsets[b] = Quaternion.Inverse(body) * align * bone.rotation;
        }
        Transform hips = _bones[RC.BODY_PELVIS];
        _pelvisOffset = Quaternion.Inverse(hips.rotation) * (UnityFrame.ToUnity(bind[RC.BODY_PELVIS].position) - hips.position);
    }

    Quaternion BodyRotationFromBone(int b)
    {
        return _bones[b].rotation * Quaternion.Inverse(_offsets[b]);
    }

    // 1. The Animator's pose as the target pose.
    void ReadAnimatorPose()
    {
        Quaternion[] bodies = _bodyRotations;
        for (int b = 0; b < RC.BODY_COUNT; ++b)
            bodies[b] = _bones[b] != null ? BodyRotationFromBone(b) : bodies[ReactCLib.BodyParent(b)];
        Transform hips = _bones[RC.BODY_PELVIS];
        _target.root_position = UnityFrame.ToReact(hips.position + hips.rotation * _pelvisOffset);
        _target.root_rotation = UnityFrame.ToReact(bodies[RC.BODY_PELVIS]);
        for (int j = 0; j < RC.JOINT_COUNT; ++j)
        {
            int child = j + 1, parent = ReactCLib.BodyParent(child);
            // mirroring is a homomorphism, so the relative rotation converts like any other
            _target.joint_rotations[j] = UnityFrame.ToReact(Quaternion.Inverse(bodies[parent]) * bodies[child]);
        }
        _target.foot_contact = new Int2(RC.CONTACT_UNKNOWN, RC.CONTACT_UNKNOWN); // the library estimates
        _character.SetTargetPose(ref _target);
    }

    // Input: the Input System's devices when the project uses it, else the legacy Input class.
    static bool ClickedThisFrame(out Vector3 screenPosition)
    {
#if ENABLE_INPUT_SYSTEM
        Mouse mouse = Mouse.current;
        screenPosition = mouse != null ? (Vector3)mouse.position.ReadValue() : Vector3.zero;
        return mouse != null && mouse.leftButton.wasPressedThisFrame;
#else
        screenPosition = Input.mousePosition;
        return Input.GetMouseButtonDown(0);
#endif
    }

    static bool ResetPressedThisFrame()
    {
#if ENABLE_INPUT_SYSTEM
        Keyboard keyboard = Keyboard.current;
        return keyboard != null && keyboard.rKey.wasPressedThisFrame;
#else
        return Input.GetKeyDown(KeyCode.R);
#endif
    }

    // 2. Click: push the nearest body at the hit point.
    void HandleClick()
    {
        Vector3 screenPosition;
        if (!ClickedThisFrame(out screenPosition)) return;
        Camera cam = pushCamera != null ? pushCamera : Camera.main;
        if (cam == null) return;
        Ray ray = cam.ScreenPointToRay(screenPosition);
        Vector3 hitPoint;
        int body;
        RaycastHit hit;
        if (Physics.Raycast(ray, out hit, maxRayDistance) && hit.transform != null && hit.transform.IsChildOf(transform))
        {
            hitPoint = hit.point; // the model's own colliders
            body = NearestBody(UnityFrame.ToReact(hitPoint));
        }
        else if (!RayHitsRagdoll(ray, out hitPoint, out body))
        {
            return;
        }
        Vec3 force = UnityFrame.ToReact(ray.direction.normalized * (pushImpulse / pushDuration));
        _character.ApplyForce(body, force, UnityFrame.ToReact(hitPoint), RC.SPACE_WORLD, pushDuration);
    }

    int NearestBody(Vec3 point)
    {
        rc_transform[] t = _character.GetBodyTransforms();
        int best = RC.BODY_ABDOMEN;
        float bestDist = float.MaxValue;
        for (int b = 0; b < RC.BODY_COUNT; ++b)
        {
            float d = (t[b].position - point).Length;
            if (d < bestDist) { bestDist = d; best = b; }
        }
        return best;
    }

    // The ray against the ragdoll's shapes' bounding boxes (the capsules' too), for models
    // without colliders.
    bool RayHitsRagdoll(Ray ray, out Vector3 point, out int body)
    {
        rc_transform[] t = _character.GetBodyTransforms();
        point = Vector3.zero;
        body = -1;
        float best = maxRayDistance;
        for (int b = 0; b < RC.BODY_COUNT; ++b)
        {
            Vector3 c;
            Quaternion r;
            UnityFrame.ToUnity(t[b], out c, out r);
            Quaternion inv = Quaternion.Inverse(r);
            Vector3 o = inv * (ray.origin - c), d = inv * ray.direction;
            Vec3 h = _halfExtents[b];
            float tmin = 0f, tmax = best;
            if (!Slab(o.x, d.x, h.x, ref tmin, ref tmax) || !Slab(o.y, d.y, h.y, ref tmin, ref tmax) ||
                !Slab(o.z, d.z, h.z, ref tmin, ref tmax))
                continue;
            best = tmin;
            body = b;
            point = ray.GetPoint(tmin);
        }
        return body >= 0;
    }

    static bool Slab(float o, float d, float h, ref float tmin, ref float tmax)
    {
        if (Mathf.Abs(d) < 1e-8f) return o >= -h && o <= h;
        float t1 = (-h - o) / d, t2 = (h - o) / d;
        if (t1 > t2) { float s = t1; t1 = t2; t2 = s; }
        tmin = Mathf.Max(tmin, t1);
        tmax = Mathf.Min(tmax, t2);
        return tmin <= tmax;
    }

    // 4. After a recovery: move this GameObject by the re-alignment, then clear it, so that
    //    the Animator's pose (and with it the next target pose) starts where the character
    //    stands. Only in KINEMATIC: while BLENDING the output still blends toward the re-aligned
    //    animation, and clearing the alignment then would pull it back.
    bool TakeAlignment()
    {
        if (_character.Phase != RC.PHASE_KINEMATIC) return false;
        rc_transform alignment = _character.Alignment;
        if (UnityFrame.IsIdentity(alignment, 1e-6f)) return false;
        Vector3 position = transform.position;
        Quaternion rotation = transform.rotation;
        UnityFrame.ApplyAlignment(alignment, ref position, ref rotation);
        transform.SetPositionAndRotation(position, rotation);
        _character.ClearAlignment();
        return true;
    }

    // 5. The output pose back onto the bones (parents first: bodies are in tree order).
    void WriteSimulatedPose()
    {
        rc_transform[] t = _character.GetBodyTransforms();
        for (int b = 0; b < RC.BODY_COUNT; ++b)
        {
            if (_bones[b] == null) continue;
            _bones[b].rotation = UnityFrame.ToUnity(t[b].rotation) * _offsets[b];
        }
        Transform hips = _bones[RC.BODY_PELVIS];
        hips.position = UnityFrame.ToUnity(t[RC.BODY_PELVIS].position) - hips.rotation * _pelvisOffset;
    }

    void LateUpdate()
    {
        if (_character == null) return;
        try
        {
            ReadAnimatorPose();
            HandleClick();
            if (ResetPressedThisFrame()) _character.Reset();
            if (s_lastStepFrame != Time.frameCount)
            {
                s_lastStepFrame = Time.frameCount;
                s_world.Step(Mathf.Min(Time.deltaTime, 0.1f));
            }
            if (TakeAlignment()) ReadAnimatorPose(); // the rig moved with this transform
            WriteSimulatedPose(); // every phase: the output pose, alignment included
        }
        catch (ReactCException e)
        {
            // RC_ERR_SIMULATION: the character was reset and the world is usable; log the rest
            if (e.Code != RC.ERR_SIMULATION) Debug.LogWarning("react_c: " + e.Message);
        }
    }

    void OnDestroy()
    {
        if (_character != null)
        {
            _character.Dispose();
            _character = null;
            if (--s_users == 0 && s_world != null)
            {
                s_world.Dispose();
                s_world = null;
            }
        }
    }

    void OnDrawGizmos()
    {
        if (!drawBodies || _character == null || !_character.IsValid) return;
        rc_transform[] t = _character.GetBodyTransforms();
        rc_character_state s = _character.State;
        Gizmos.color = s.phase == RC.PHASE_KINEMATIC ? Color.green : s.phase == RC.PHASE_FALLEN ? Color.red : Color.yellow;
        for (int b = 0; b < RC.BODY_COUNT; ++b)
        {
            Vector3 c;
            Quaternion r;
            UnityFrame.ToUnity(t[b], out c, out r);
            Gizmos.matrix = Matrix4x4.TRS(c, r, Vector3.one);
            Vec3 h = _halfExtents[b]; // extents are sizes, not directions: no mirroring
            Gizmos.DrawWireCube(Vector3.zero, new Vector3(2f * h.x, 2f * h.y, 2f * h.z));
        }
        Gizmos.matrix = Matrix4x4.identity;
        if (s.step_phase != RC.STEP_NONE)
        {
            Gizmos.color = Color.cyan;
            Gizmos.DrawSphere(UnityFrame.ToUnity(s.foot_target), 0.04f);
        }
    }
}
