// neckload's one lit shader: instanced meshes (bones, unit cylinders, cones
// and spheres), a headlight with hemisphere ambient and a soft specular.

struct Globals {
    clip_from_world: mat4x4<f32>,
    eye: vec4<f32>,
    light_dir: vec4<f32>,
};

@group(0) @binding(0) var<uniform> globals: Globals;

struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) m0: vec4<f32>,
    @location(3) m1: vec4<f32>,
    @location(4) m2: vec4<f32>,
    @location(5) m3: vec4<f32>,
    @location(6) color: vec4<f32>,
    @location(7) ao: f32,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec4<f32>,
    @location(3) ao: f32,
};

@vertex
fn vs_main(v: VertexIn) -> VertexOut {
    let m = mat4x4<f32>(v.m0, v.m1, v.m2, v.m3);
    let world = m * vec4<f32>(v.position, 1.0);
    // Normals by the cofactor matrix (inverse transpose up to scale), right
    // for the non-uniform scale of tubes.
    let a = v.m0.xyz;
    let b = v.m1.xyz;
    let c = v.m2.xyz;
    let cof = mat3x3<f32>(cross(b, c), cross(c, a), cross(a, b));
    var out: VertexOut;
    out.clip = globals.clip_from_world * world;
    out.world = world.xyz;
    out.normal = cof * v.normal;
    out.color = v.color;
    out.ao = v.ao;
    return out;
}

@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    var n = normalize(in.normal);
    if (!front) {
        n = -n;
    }
    let l = normalize(globals.light_dir.xyz);
    let to_eye = normalize(globals.eye.xyz - in.world);
    let diffuse = max(dot(n, l), 0.0);
    let hemi = 0.5 + 0.5 * n.z;
    let h = normalize(l + to_eye);
    let spec = pow(max(dot(n, h), 0.0), 48.0) * 0.18;
    let rim = pow(1.0 - max(dot(n, to_eye), 0.0), 3.0) * 0.10;
    // Baked ambient occlusion (1 for tubes and arrows) darkens the ambient
    // fully and the direct light partly: creases and foramina of the bones.
    let ao = in.ao;
    let light = ao * (0.18 + 0.22 * hemi) + (0.45 + 0.55 * ao) * 0.72 * diffuse;
    let rgb = in.color.rgb * light + vec3<f32>((spec + rim) * (0.5 + 0.5 * ao));
    return vec4<f32>(rgb, in.color.a);
}
